"""The DAIDALUS-compatible replay of .daa files and pairs CSVs (python -m pipeline.replay.cli): the command, the configuration it reads, the references it compares with."""
