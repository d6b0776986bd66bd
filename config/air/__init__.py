"""The air kind's configuration: the schema, its checks, and its conversion to models.air objects."""
