# csc3d::ompl (the OMPL state space plugin).
