"""Routes: monotone legs joined at waypoints, string pulling and the route objective."""
