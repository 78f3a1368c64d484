# Type stubs of the package footing (python/footing/__init__.py).
from os import PathLike
from typing import Any, Callable, Iterable, Mapping, Optional, Union

import numpy as np
import numpy.typing as npt

from ._footing import Contact as Contact
from ._footing import Event as Event
from ._footing import LegLoad as LegLoad
from ._footing import Pose as Pose
from ._footing import ScenarioError as ScenarioError
from ._footing import Simulation as Simulation
from ._footing import Statics as Statics
from ._footing import Scenario as _CoreScenario

__version__: str
SWEEP_COLUMNS: tuple[tuple[str, str], ...]

QRange = Union[tuple[float, float, int], str]
Progress = Optional[Callable[[int, int], None]]

def builtin_names() -> list[str]: ...
def scenario_keys() -> list[dict[str, str]]: ...

class Drawing(str):
    def _repr_svg_(self) -> str: ...

class MapResult(dict[str, npt.NDArray[Any]]):
    key: str

class Scenario(_CoreScenario):
    def __init__(self, **keys: Any) -> None: ...
    @classmethod
    def _make(cls, file: Optional[str], text: Optional[str], source: str, directory: str,
              overrides: Iterable[str]) -> "Scenario": ...
    @classmethod
    def from_file(cls, path: Union[str, PathLike[str]]) -> "Scenario": ...
    @classmethod
    def from_yaml(cls, text: str, source: str = ..., directory: Union[str, PathLike[str]] = ...
                  ) -> "Scenario": ...
    @classmethod
    def from_dict(cls, keys: Mapping[str, Any], source: str = ...,
                  directory: Union[str, PathLike[str]] = ...) -> "Scenario": ...
    @classmethod
    def builtin(cls, name: str) -> "Scenario": ...
    def with_(self, **changes: Any) -> "Scenario": ...
    def __repr__(self) -> str: ...
    def draw(self, q: Optional[float] = None, width: int = 820) -> Drawing: ...
    def sweep(self, q: Union[npt.ArrayLike, QRange], columns: Optional[Union[str, Iterable[str]]] = None,
              threads: int = 0, progress: Progress = None, block: int = 256
              ) -> dict[str, npt.NDArray[Any]]: ...
    def map(self, q: QRange, key: str, values: QRange, threads: int = 0, progress: Progress = None,
            block: int = 256) -> MapResult: ...
    def simulate(self, q0: Optional[float] = None, v0: float = 0.0, t_end: Optional[float] = None,
                 samples_every: Optional[float] = None) -> Simulation: ...
