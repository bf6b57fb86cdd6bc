"""How far apart the backends are and what each costs: image comparison between backends
(``compare``), each WGSL lighting term on the GPU against float64 (``probes``), the extreme-input
probes (``stability``) and error against run time over quality knobs (``report``, which runs the
``sweep`` and writes the ``report_files``)."""
