"""Meshes, builders, spring stencils, pin selectors and signed-distance colliders."""
