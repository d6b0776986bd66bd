"""Readers of external formats: DAIDALUS .daa and pairs CSV, Imazu encounter CSV, census and GeoTIFF layers."""
