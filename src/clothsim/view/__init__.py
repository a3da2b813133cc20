"""``clothsim view``: a local web server for the page that plays runs, and the runs it may read."""
