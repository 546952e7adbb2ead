# OMPL tests.
