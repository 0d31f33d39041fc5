# Type stubs of the rtire package (docs/python.md). Units SI, axes ISO-W: see rtire/__init__.py.
from typing import Any, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
HEALTH_BITS: Dict[str, int]
EXTRA_NAMES: List[str]
MANOEUVRE_NAMES: List[str]
TIRE_INPUT_NAMES: List[str]
TIRE_WHEEL_INPUTS: Dict[str, int]

ArrayLike = npt.ArrayLike
Arrays = Dict[str, np.ndarray]

class LoadError(ValueError):
    key: str       # the property-file key concerned, '' if none
    line: int      # 1-based line, 0 if none
    column: int    # 1-based column, 0 if none
    status: str    # 'parse error', 'missing key', 'invalid parameter', 'file error', ...

class Tyre:
    name: str
    text: str
    warnings: str
    @property
    def law(self) -> str: ...
    @property
    def geometry(self) -> Dict[str, float]: ...
    @staticmethod
    def load(path: str) -> "Tyre": ...
    @staticmethod
    def builtin(name: str) -> "Tyre": ...
    @staticmethod
    def from_text(name: str, text: str) -> "Tyre": ...
    def evaluate(self, fz: ArrayLike, kappa: ArrayLike, alpha: ArrayLike, gamma: ArrayLike = ...,
                 vx: ArrayLike = ..., omega: Optional[ArrayLike] = ..., p: Optional[ArrayLike] = ...,
                 phit: ArrayLike = ..., mu: ArrayLike = ..., outputs: str = ...,
                 out: Optional[Arrays] = ...) -> Arrays: ...

class Tire:
    def __init__(self, tyre: Tyre, config: Optional[Mapping[str, Any]] = ..., dt_s: float = ...) -> None: ...
    def step(self, **inputs: float) -> Dict[str, Union[float, int]]: ...
    def run(self, inputs: Mapping[str, ArrayLike]) -> Arrays: ...
    def step_wheel(self, **inputs: ArrayLike) -> Dict[str, Any]: ...
    def run_wheel(self, inputs: Mapping[str, ArrayLike]) -> Arrays: ...
    def save(self) -> bytes: ...
    def restore(self, state: bytes) -> None: ...
    def reset(self) -> None: ...
    @property
    def time_s(self) -> float: ...
    @property
    def dt_s(self) -> float: ...

class DriveResult:
    history: Arrays
    checks: List[Tuple[str, bool, str]]
    notes: List[str]
    title: str
    model: str
    bode: Arrays
    @property
    def passed(self) -> bool: ...

class RigResult:
    history: Arrays
    status: str
    message: str
    dead_load_N: float

def drive(vehicle: str = ..., manoeuvre: str = ..., model: Optional[str] = ...,
          front: Union[Tyre, str, None] = ..., rear: Union[Tyre, str, None] = ..., out: Optional[str] = ...,
          **options: Any) -> DriveResult: ...
def rig(tyre: Tyre, duration_s: float, dt_s: float = ..., shape: str = ..., **setup: Any) -> RigResult: ...
def builtin_names() -> List[str]: ...
def health_names(bits: int) -> List[str]: ...
