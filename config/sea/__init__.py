"""The sea kind's configuration: the schema, its checks, and its conversion to models.sea objects."""
