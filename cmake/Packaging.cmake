# Installed CMake package (find_package(csc3d CONFIG)): see src/ompl helper.
