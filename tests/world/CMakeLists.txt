# World tests.
