"""Array aliases, small linear-algebra helpers and the error types every layer shares."""
