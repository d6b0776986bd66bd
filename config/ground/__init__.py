"""The ground kind's configuration: the schema, its checks, and its conversion to models.ground objects."""
