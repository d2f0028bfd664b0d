"""The papers' experiments, one module each (``improved_astar``, ``dwa_static``, ``dwa_dynamic``, ``dwa_density``),
each exporting ``EXPERIMENT`` for ``gridnav reproduce``; ``common`` (entries, rows, labels), ``density_maps`` (the
density sweep's maps) and ``scene_plot`` (figures of the static scene) are what they share."""
