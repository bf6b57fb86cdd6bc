"""The interactive preview of ``a4wgpu view``: the window (``window``), its camera keys and
mouse (``camera_control``) and the live reload's file watcher (``watcher``)."""
