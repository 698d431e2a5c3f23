"""render_mode="rgb_array": the board of an environment drawn by the offscreen renderer (OpenGL through EGL, Mesa's
software renderer where there is no GPU), as brio-view --offscreen draws it."""

from . import _brio


class Renderer:
    """Frames of one environment's board, width x height pixels."""

    def __init__(self, core, width, height):
        if not _brio.has_renderer:
            raise RuntimeError("render: brio was built without the offscreen renderer (it needs OpenGL with EGL and "
                               "FreeType: Debian's libgl-dev libegl-dev libfreetype-dev)")
        self._core = core
        self._renderer = _brio.Renderer(core, int(width), int(height))

    def frame(self):
        """The board now: an array of height x width x 3 uint8 (RGB, the top row first)."""
        return self._renderer.frame(self._core)

    def patch(self, span):
        """span x span metres of the board around the ball from straight above: height x width uint8 luminance,
        image right along the board's +x, up along +y."""
        return self._renderer.patch(self._core, float(span))
