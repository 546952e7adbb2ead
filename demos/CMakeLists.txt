# Demos.
