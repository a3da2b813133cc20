"""Preview images and videos of finished runs; draws, never simulates."""
