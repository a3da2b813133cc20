"""Scene files, outputs and exporters: everything that touches the file system."""
