# csc3d::world (FCL cylinders, mission files).
