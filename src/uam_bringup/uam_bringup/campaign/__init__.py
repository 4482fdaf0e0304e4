"""Campaigns: many runs of the paper's scenarios over realizations and grids, on Dask,
and their statistics (docs/campaigns.md)."""
