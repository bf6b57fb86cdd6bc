"""The interactive preview of ``a4wgpu view``: the window (``window``) on a display that
``display`` checks first, its camera keys and mouse (``camera_control``) and the live reload's
file watcher (``watcher``)."""
