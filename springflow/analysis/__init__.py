"""Observables, one module per observable."""
