# The csc3d command-line program (see src/cli).
