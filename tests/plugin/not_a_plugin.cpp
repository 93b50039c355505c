// A shared library without armando's entry points: loading it must be a clear error.
extern "C" int some_function() { return 42; }
