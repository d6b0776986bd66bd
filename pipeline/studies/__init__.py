"""Studies over many runs: the thesis tables, the ground study, the safety metrics, the ship benchmark, the SUM agreement and the documents' index (experiment=paper)."""
