"""One module per CLI stage: a function from config (and upstream artifacts) to arrays and metrics."""
