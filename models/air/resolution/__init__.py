"""Resolution: the Resolver protocol and its implementations, the fast-time flight of a manoeuvre and its return to the route, and the thesis' cost."""
