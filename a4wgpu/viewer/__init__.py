"""The interactive preview of ``a4wgpu view``: the window (``window``: what it shows and what
its keys do) on a display that ``display`` checks first, presenting frames (``present``), its
event loop and Ctrl-C (``loop``), the live reload (``reload``, over ``watcher``'s file watcher)
and its camera keys and mouse (``camera_control``)."""
