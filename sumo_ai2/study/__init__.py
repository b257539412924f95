"""Parameter studies: many analysis runs of one scenario over a grid of parameters and seeds, on Dask."""
