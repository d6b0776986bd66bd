"""The surveillance sensors' configuration: the schema, its checks, and its conversion to models.air.surveillance objects."""
