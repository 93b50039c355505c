"""Python tools shipped with armando (post-processing of its output files)."""
