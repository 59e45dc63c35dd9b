"""Shortest paths on grids: 8-connected grid paths, line of sight, any-angle references."""
