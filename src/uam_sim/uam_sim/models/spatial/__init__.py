"""The spatial plant model (docs/spatial_model.md)."""
