"""Drawing a running SUMO network into an RGB array, without a display (``render_mode="rgb_array"``).

The network's geometry comes from its net file (sumolib); each frame asks the running simulation
for the lanes' queues, the lights' signal states and the vehicles' positions, and matplotlib's Agg
canvas rasterises it. No X server, no sumo-gui.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sb3_maddpg.envs.errors import ScenarioError

# SUMO's link states (TraCI's getRedYellowGreenState letters): green, yellow, red, off/other
STATE_COLOURS = {
    "G": "#00b400",
    "g": "#00b400",
    "s": "#00b400",
    "y": "#ffc800",
    "Y": "#ffc800",
    "u": "#ffc800",
    "r": "#e00000",
    "R": "#e00000",
}
OTHER_STATE = "#808080"  # off, blinking: a light not signalling this lane
STATE_RANK = "GgsyYurR"  # what a lane's marker shows when its links differ: its most permissive state
VEHICLE_LENGTH_M = 7.5  # the road space of one halting vehicle (SUMO's default length plus gap)


class NetworkRenderer:
    """Draws frames of a SUMO network: lanes coloured by queue, signal states, vehicles, time and a title.

    :param net_file: the network's .net.xml
    :param tls_ids: the traffic lights whose signal states are drawn (at the ends of their incoming lanes)
    :param queue_lanes: the lanes coloured by their queue (the lights' incoming lanes); the others are grey
    :param size: the frame's (width, height) in pixels
    :param title: what the frame's caption names (the controller)
    """

    def __init__(
        self,
        net_file: str | Path,
        tls_ids: Sequence[str],
        queue_lanes: Sequence[str],
        size: tuple[int, int] = (640, 640),
        title: str = "",
    ) -> None:
        # Imported here: rendering is optional, and matplotlib and sumolib's net reader take a while.
        import sumolib
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.collections import LineCollection
        from matplotlib.figure import Figure

        self.tls_ids = tuple(tls_ids)
        self.title = title
        net = sumolib.net.readNet(str(net_file), withInternal=False)
        lanes = {lane.getID(): lane for edge in net.getEdges() for lane in edge.getLanes()}
        self.queue_lanes = tuple(lane for lane in queue_lanes if lane in lanes)
        others = [lane for lane in lanes if lane not in set(self.queue_lanes)]
        capacity = [max(lanes[lane].getLength() / VEHICLE_LENGTH_M, 1.0) for lane in self.queue_lanes]
        self._capacity = np.array(capacity)
        self._stop_line = {lane_id: lane.getShape()[-1] for lane_id, lane in lanes.items()}

        width, height = size
        dpi = 100
        self.figure = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
        self._canvas = FigureCanvasAgg(self.figure)
        ax = self.figure.add_axes((0.02, 0.02, 0.96, 0.90))
        ax.set_aspect("equal")
        ax.set_axis_off()
        (xmin, ymin), (xmax, ymax) = net.getBBoxXY()
        pad = 0.03 * max(xmax - xmin, ymax - ymin, 1.0)
        ax.set_xlim(xmin - pad, xmax + pad)
        ax.set_ylim(ymin - pad, ymax + pad)
        ax.add_collection(LineCollection([lanes[lane].getShape() for lane in others], colors="#c8c8c8", linewidths=1.0))
        self._queues = LineCollection(
            [lanes[lane].getShape() for lane in self.queue_lanes], cmap="RdYlGn_r", linewidths=2.5, zorder=2
        )
        self._queues.set_clim(0.0, 1.0)
        ax.add_collection(self._queues)
        self._vehicles = ax.scatter([], [], s=6, c="#1f3fbf", zorder=4)
        self._signals = ax.scatter([], [], s=22, marker="s", zorder=3, edgecolors="none")
        self._caption = self.figure.text(0.5, 0.955, "", ha="center", va="center", fontsize=11)

    def frame(self, api: Any, sim_time: float) -> np.ndarray:
        """One frame of the running simulation: a ``(height, width, 3)`` uint8 array.

        :param api: the running simulation's TraCI-compatible API (libsumo or a traci connection)
        :param sim_time: the simulation time to print
        """
        halting = np.array([api.lane.getLastStepHaltingNumber(lane) for lane in self.queue_lanes], dtype=float)
        self._queues.set_array(np.minimum(halting / self._capacity, 1.0) if len(halting) else halting)
        points, colours = self._signal_markers(api)
        self._signals.set_offsets(points if points else np.empty((0, 2)))
        self._signals.set_facecolors(colours or "none")
        ids = api.vehicle.getIDList()
        self._vehicles.set_offsets(np.array([api.vehicle.getPosition(v) for v in ids]) if ids else np.empty((0, 2)))
        caption = f"{self.title}    t = {sim_time:.0f} s    {len(ids)} vehicles" if self.title else f"t = {sim_time:.0f} s"
        self._caption.set_text(caption)
        self._canvas.draw()
        return np.asarray(self._canvas.buffer_rgba())[..., :3].copy()

    def _signal_markers(self, api: Any) -> tuple[list[tuple[float, float]], list[str]]:
        """Each incoming lane's stop line, coloured by the most permissive state of its links."""
        best: dict[str, str] = {}
        for tls in self.tls_ids:
            state = api.trafficlight.getRedYellowGreenState(tls)
            for links, letter in zip(api.trafficlight.getControlledLinks(tls), state):
                for incoming, _, _ in links:
                    held = best.get(incoming)
                    if held is None or _rank(letter) < _rank(held):
                        best[incoming] = letter
        lanes = [lane for lane in best if lane in self._stop_line]
        return [self._stop_line[lane] for lane in lanes], [STATE_COLOURS.get(best[lane], OTHER_STATE) for lane in lanes]


def _rank(letter: str) -> int:
    return STATE_RANK.index(letter) if letter in STATE_RANK else len(STATE_RANK)


def check_display() -> None:
    """Refuse sumo-gui where there is no display to show it on (a headless Linux machine)."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise ScenarioError(
            "render_mode='human' needs a display for sumo-gui, and DISPLAY is not set: "
            "use render_mode='rgb_array' for frames without one"
        )
