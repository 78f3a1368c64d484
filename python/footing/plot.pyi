# Type stubs of footing.plot (python/footing/plot.py).
from typing import Any, Optional

import numpy.typing as npt
from matplotlib.axes import Axes

from . import MapResult, Pose, Scenario

def friction(scenario: Scenario, q: Any, ax: Optional[Axes] = None,
             table: Optional[dict[str, npt.NDArray[Any]]] = None, threads: int = 0) -> Axes: ...
def terrain(scenario: Scenario, x_range: Optional[tuple[float, float]] = None,
            ax: Optional[Axes] = None, max_step: float = 1e-3) -> Axes: ...
def robot(pose: Pose, scenario: Optional[Scenario] = None, ax: Optional[Axes] = None,
          margin: float = 0.05) -> Axes: ...
def heat_map(result: MapResult, mu: Optional[float] = None, ax: Optional[Axes] = None,
             cmap: str = "viridis") -> Axes: ...
