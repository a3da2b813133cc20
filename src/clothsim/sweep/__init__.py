"""Many runs of one scene: sweep plans (pure), one run in a worker, the manifest and dataset, and the Dask runner
(the only module that imports dask)."""
