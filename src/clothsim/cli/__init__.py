"""The ``clothsim`` command line."""
