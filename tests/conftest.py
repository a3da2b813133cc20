"""Shared fixtures; ``builders`` (beside this file) holds the model builders tests use."""
