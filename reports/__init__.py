"""Writers of the run outputs: atomic files, results, the documents' tables, alerts and bands CSVs."""
