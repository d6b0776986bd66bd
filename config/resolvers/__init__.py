"""The resolvers' configuration (bands, TCAS II, plug-ins, cost, recovery), shared by the air, traffic and safety kinds: schema, checks, conversion to models.air objects."""
