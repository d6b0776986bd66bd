"""The safety kind's configuration: the schema, its checks, and its conversion to models.air.safety objects."""
