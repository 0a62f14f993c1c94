"""Look: an animated 3-D view of a run in one self-contained HTML file (three.js inlined;
opens offline), and a video of it through a headless Chromium (docs/view.md).

``write_view(result, "run.html")`` (:mod:`.page`), ``write_video("run.html", "run.mp4")``
(:mod:`.video`, driving the browser of :mod:`.browser`).
"""

from truckdyn.view.page import ViewError, write_view

__all__ = ["ViewError", "write_view"]
