add_subdirectory(armando)
