"""The traffic kind's configuration: the schema, its checks, and its conversion to models.air.traffic objects."""
