"""Occupancy grids: the map class, map and scenario files, the paper's 20 maps, drawing."""
