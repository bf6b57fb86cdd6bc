"""What the package writes and shows while it works: atomic PNG / .npy / text outputs with one
naming rule (``files``) and progress on a terminal (``progress``)."""
