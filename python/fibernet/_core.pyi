"""Type stubs of the extension module `fibernet._core` (re-exported by `fibernet`)."""

import os
from typing import Any, Generic, Iterator, Literal, TypeVar, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str

F64 = NDArray[np.float64]
T = TypeVar("T", float, F64)
Kernel = Literal["virial", "unit"]

class FiberError(ValueError):
    """Bad input or a failed solve; `str(e)` is the command line's one-line message."""

    kind: str

class _Record(Generic[T]):
    def keys(self) -> list[str]: ...
    def values(self) -> list[Any]: ...
    def items(self) -> list[tuple[str, Any]]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def __getitem__(self, key: str) -> Any: ...
    def __contains__(self, key: object) -> bool: ...
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[str]: ...
    def __class_getitem__(cls, item: Any) -> Any: ...

class PaperLaw:
    """T = eta e (e < 0), T = e/(1 - e/eps*)^2 (e >= 0)."""

    def __init__(self, eta: float, eps_star: float = ...) -> None: ...
    @staticmethod
    def bilinear(eta: float) -> PaperLaw: ...
    @staticmethod
    def material_linear() -> PaperLaw: ...
    @property
    def eta(self) -> float: ...
    @property
    def eps_star(self) -> float: ...
    @overload
    def tension(self, e: float) -> float: ...
    @overload
    def tension(self, e: ArrayLike) -> F64: ...
    @overload
    def energy(self, e: float) -> float: ...
    @overload
    def energy(self, e: ArrayLike) -> F64: ...

class LinearLaw:
    """T = e on both branches."""

    def __init__(self) -> None: ...
    @property
    def eta(self) -> float: ...
    @property
    def eps_star(self) -> float: ...
    @overload
    def tension(self, e: float) -> float: ...
    @overload
    def tension(self, e: ArrayLike) -> F64: ...
    @overload
    def energy(self, e: float) -> float: ...
    @overload
    def energy(self, e: ArrayLike) -> F64: ...

class SaenopyLaw:
    """saenopy's semi-affine fiber law: stiffness k exp(e/d0) buckled, k, then k exp((e - lambda_s)/ds)."""

    def __init__(
        self,
        k: float,
        d0: float | None = None,
        lambda_s: float | None = None,
        ds: float | None = None,
    ) -> None: ...
    @property
    def k(self) -> float: ...
    @property
    def d0(self) -> float | None: ...
    @property
    def lambda_s(self) -> float | None: ...
    @property
    def ds(self) -> float | None: ...
    @property
    def eta(self) -> float: ...
    @property
    def eps_star(self) -> float: ...
    @overload
    def tension(self, e: float) -> float: ...
    @overload
    def tension(self, e: ArrayLike) -> F64: ...
    @overload
    def energy(self, e: float) -> float: ...
    @overload
    def energy(self, e: ArrayLike) -> F64: ...

AnyLaw = PaperLaw | LinearLaw | SaenopyLaw
Dim = Literal[2, 3]

class StressState(_Record[Any]):
    """W, Piola and Cauchy stresses of a deformation gradient (keys of `fibernet stress --json`)."""

    dim: int
    deformation: F64
    j: Any
    energy: Any
    piola: F64
    cauchy: F64
    principal_stretches: F64
    principal_cauchy: F64
    fb: Any
    def __init__(self, *values: Any) -> None: ...

class RheometerPoint(_Record[Any]):
    """Simple shear or extension at gamma (keys of `fibernet shear --gamma G --json`)."""

    gamma: Any
    energy: Any
    dw_dgamma: Any
    cauchy: F64
    piola: F64
    principal_stretches: F64
    fb: Any
    def __init__(self, *values: Any) -> None: ...

class UniaxialPoint(_Record[T]):
    stretch: T
    reduced: T | None
    lambda_x: T
    ln_lambda_x: T
    k: T
    ln_k: T
    nu: T
    s: T
    rho: T
    ln_rho: T
    fb: T
    alpha0: T
    sigma_zz: T
    ln_sigma_zz: T
    e_zz: T
    ln_e_zz: T
    e_tangent: T
    ln_e_tangent: T
    strain: T
    dln_lambda_x: T
    def __init__(self, *values: Any) -> None: ...

class HeldPoint(_Record[T]):
    """Stretch thinning in 3D: the keys of UniaxialPoint and lambda_y, sigma_yy, dsigma_yy."""

    stretch: T
    reduced: T | None
    lambda_x: T
    ln_lambda_x: T
    k: T
    ln_k: T
    nu: T
    s: T
    rho: T
    ln_rho: T
    fb: T
    alpha0: T
    sigma_zz: T
    ln_sigma_zz: T
    e_zz: T
    ln_e_zz: T
    e_tangent: T
    ln_e_tangent: T
    strain: T
    dln_lambda_x: T
    lambda_y: T
    sigma_yy: T
    dsigma_yy: T
    def __init__(self, *values: Any) -> None: ...

class Limits(_Record[T]):
    eta: T
    eps_star: T | None
    nu_c: T
    alpha0_c: T
    e0_zz: T
    fb_small: T
    rho_slope: T
    n: T
    alpha0_far: T
    fb_far: T
    nu_lock: T | None
    fb_lock: T | None
    def __init__(self, *values: Any) -> None: ...

class SphereLimits(_Record[float]):
    eta: float
    eps_star: float | None
    nu_c: float
    alpha0_c: float
    e0_zz: float
    fb_small: float
    rho_slope: float
    n3: float
    alpha0_far: float
    fb_far: float
    nu_lock: float | None
    fb_lock: float | None
    held_collapse: float | None
    held_collapse_reduced: float | None
    def __init__(self, *values: Any) -> None: ...

class FarFieldCurve(_Record[T]):
    n: T
    h: T
    g0: T
    def __init__(self, *values: Any) -> None: ...

class NearLock(_Record[float]):
    c: float
    d: float
    lock: float
    def __init__(self, *values: Any) -> None: ...

class SmallStretchSeries(_Record[F64]):
    nu: F64
    lambda_x: F64
    rho: F64
    e_zz: F64
    def __init__(self, *values: Any) -> None: ...

class CellFields(_Record[T]):
    r: T
    u: T
    lambda_r: T
    lambda_phi: T
    k: T
    s: T
    rho: T
    rho_excess: T
    fb: T
    alpha0: T
    sigma_rr: T
    sigma_pp: T
    c_rr: T
    c_pp: T
    local_exponent: T
    def __init__(self, *values: Any) -> None: ...

class SphereCellFields(_Record[T]):
    r: T
    u: T
    lambda_r: T
    lambda_phi: T
    k: T
    s3: T
    rho: T
    rho_excess: T
    fb: T
    alpha0: T
    sigma_rr: T
    sigma_pp: T
    c_rr: T
    c_pp: T
    local_exponent: T
    def __init__(self, *values: Any) -> None: ...

class CellPoint(_Record[float]):
    r: float
    ep: float
    er: float
    sigma_rr: float
    sigma_pp: float
    c_rr: float
    c_pp: float
    alpha0: float
    def __init__(self, *values: Any) -> None: ...

class CellCurve(_Record[T]):
    n: T | None
    lambda_r_c: T
    lambda_phi_c: T
    k_c: T
    s_c: T
    rho_c: T
    fb_c: T
    traction: T
    contraction: T
    amplitude: T | None
    def __init__(self, *values: Any) -> None: ...

class SphereCellCurve(_Record[T]):
    n: T | None
    lambda_r_c: T
    lambda_phi_c: T
    k_c: T
    s3_c: T
    rho_c: T
    fb_c: T
    traction: T
    contraction: T
    amplitude: T | None
    def __init__(self, *values: Any) -> None: ...

class Figure(_Record[Any]):
    path: os.PathLike[str]
    file: str
    title: str
    series: int
    legend_entries: int
    def __init__(self, *values: Any) -> None: ...

class Cell:
    """A solved cell problem; keys as `fibernet cell --json`."""

    @property
    def n(self) -> float | None: ...
    @property
    def lambda_r_c(self) -> float: ...
    @property
    def lambda_phi_c(self) -> float: ...
    @property
    def k_c(self) -> float: ...
    @property
    def s_c(self) -> float: ...
    @property
    def s3_c(self) -> float | None: ...
    @property
    def dim(self) -> int: ...
    @property
    def rho_c(self) -> float: ...
    @property
    def fb_c(self) -> float: ...
    @property
    def traction(self) -> float: ...
    @property
    def contraction(self) -> float: ...
    @property
    def amplitude(self) -> float | None: ...
    @property
    def fields(self) -> CellFields[F64] | SphereCellFields[F64]: ...
    @property
    def boundary(self) -> CellPoint: ...
    @property
    def model(self) -> Model: ...
    @overload
    def fields_at(self, radii: float) -> CellFields[float] | SphereCellFields[float]: ...
    @overload
    def fields_at(self, radii: ArrayLike) -> CellFields[F64] | SphereCellFields[F64]: ...
    def keys(self) -> list[str]: ...
    def to_dict(self) -> dict[str, Any]: ...
    def __getitem__(self, key: str) -> Any: ...

class Model:
    """A fiber law and a stress kernel: the whole model of one network."""

    def __init__(self, law: AnyLaw, kernel: Kernel = "virial") -> None: ...
    @property
    def law(self) -> AnyLaw: ...
    @property
    def kernel(self) -> Kernel: ...
    @overload
    def stress(self, l1: float, l2: float) -> tuple[float, float]: ...
    @overload
    def stress(self, l1: ArrayLike, l2: ArrayLike) -> tuple[F64, F64]: ...
    @overload
    def uniaxial(
        self,
        stretch: float | None = None,
        reduced: float | None = None,
        strain: float | None = None,
        dim: Dim = 2,
        lateral: Literal["free", "held"] = "free",
    ) -> UniaxialPoint[float] | HeldPoint[float]: ...
    @overload
    def uniaxial(
        self,
        stretch: ArrayLike | None = None,
        reduced: ArrayLike | None = None,
        strain: ArrayLike | None = None,
        dim: Dim = 2,
        lateral: Literal["free", "held"] = "free",
    ) -> UniaxialPoint[F64] | HeldPoint[F64]: ...
    def sweep(
        self,
        n: int = 100,
        max_strain: float | None = None,
        dim: Dim = 2,
        lateral: Literal["free", "held"] = "free",
    ) -> UniaxialPoint[F64] | HeldPoint[F64]: ...
    def stress_state(self, f: ArrayLike) -> StressState: ...
    def piola_tangent(self, f: ArrayLike) -> F64: ...
    def held_collapse(self) -> dict[str, float | None] | None: ...
    def shear(self, gamma: ArrayLike, dim: Dim = 2) -> RheometerPoint: ...
    def extension(self, gamma: ArrayLike, dim: Dim = 2) -> RheometerPoint: ...
    def network_uniaxial(
        self,
        network: Network,
        max_reduced: float | None = None,
        max_stretch: float | None = None,
        steps: int = 20,
        bins: int = 18,
        positions: bool = False,
    ) -> dict[str, Any]: ...
    def network_uniaxial_ensemble(
        self,
        seeds: int = 4,
        seed: int = 1,
        width: float = 70.0,
        height: float = 70.0,
        z: float = 12.0,
        max_reduced: float | None = None,
        max_stretch: float | None = None,
        steps: int = 20,
        bins: int = 18,
        threads: int | None = None,
    ) -> dict[str, Any]: ...
    def network_cell_ensemble(
        self,
        contraction: float,
        seeds: int = 4,
        seed: int = 1,
        inner: float = 2.0,
        outer: float = 110.0,
        z: float = 12.0,
        steps: int = 10,
        bins: int = 12,
        threads: int | None = None,
    ) -> dict[str, Any]: ...
    def network_cell(
        self,
        network: Network,
        contraction: float,
        steps: int = 10,
        bins: int = 12,
        radius: float | None = None,
        positions: bool = False,
    ) -> dict[str, Any]: ...
    def cell(
        self,
        contraction: float | None = None,
        traction: float | None = None,
        outer: float | None = None,
        points: int = 50,
        r_max: float | None = None,
        far_start: float = 1e5,
        rtol: float = 1e-13,
        dim: Dim = 2,
    ) -> Cell: ...
    @overload
    def traction_curve(
        self,
        contractions: float,
        far_start: float = 1e5,
        rtol: float = 1e-13,
        dim: Literal[2] = 2,
    ) -> CellCurve[float]: ...
    @overload
    def traction_curve(
        self,
        contractions: ArrayLike,
        far_start: float = 1e5,
        rtol: float = 1e-13,
        dim: Literal[2] = 2,
    ) -> CellCurve[F64]: ...
    @overload
    def traction_curve(
        self,
        contractions: float,
        far_start: float = 1e5,
        rtol: float = 1e-13,
        *,
        dim: Literal[3],
    ) -> SphereCellCurve[float]: ...
    @overload
    def traction_curve(
        self,
        contractions: ArrayLike,
        far_start: float = 1e5,
        rtol: float = 1e-13,
        *,
        dim: Literal[3],
    ) -> SphereCellCurve[F64]: ...
    @overload
    def limits(self, dim: Literal[2] = 2) -> Limits[float]: ...
    @overload
    def limits(self, dim: Literal[3]) -> SphereLimits: ...
    def series(self, order: int = 6, dim: Dim = 2) -> SmallStretchSeries: ...
    def far_field(self) -> FarFieldCurve[float]: ...
    def near_lock(self) -> NearLock: ...
    def derive(self, topic: str) -> str: ...

@overload
def limits(eta: float, eps_star: float | None = None) -> Limits[float]: ...
@overload
def limits(eta: ArrayLike, eps_star: ArrayLike | None = None) -> Limits[F64]: ...
@overload
def far_field(
    eta: float, eps_star: float | None = None, kernel: Kernel = "virial"
) -> FarFieldCurve[float]: ...
@overload
def far_field(
    eta: ArrayLike, eps_star: ArrayLike | None = None, kernel: Kernel = "virial"
) -> FarFieldCurve[F64]: ...
def topics() -> dict[str, str]: ...
def figures(out_dir: str | os.PathLike[str], set: str = "all") -> list[Figure]: ...

class Network:
    """A planar fiber network: nodes, fibers, rest lengths and named node groups."""

    def __init__(
        self,
        nodes: ArrayLike,
        fibers: ArrayLike,
        rest_lengths: ArrayLike | None = None,
        groups: dict[str, list[int]] | None = None,
    ) -> None: ...
    @property
    def nodes(self) -> NDArray[np.float64]: ...
    @property
    def fibers(self) -> NDArray[np.int64]: ...
    @property
    def rest_lengths(self) -> NDArray[np.float64]: ...
    @property
    def groups(self) -> dict[str, NDArray[np.int64]]: ...
    @property
    def meta(self) -> dict[str, Any]: ...
    def to_json(self) -> str: ...
    @staticmethod
    def from_json(text: str) -> Network: ...
    def write(self, path: str | os.PathLike[str]) -> None: ...
    def stats(
        self,
        width: float | None = None,
        height: float | None = None,
        inner: float | None = None,
        outer: float | None = None,
    ) -> dict[str, Any]: ...
    def to_vtk(
        self, law: PaperLaw | LinearLaw, positions: ArrayLike | None = None, title: str = ...
    ) -> str: ...
    def to_svg(
        self, law: PaperLaw | LinearLaw, positions: ArrayLike | None = None, title: str = ...
    ) -> str: ...
    def to_nodes_csv(self, positions: ArrayLike | None = None) -> str: ...
    def to_fibers_csv(
        self, law: PaperLaw | LinearLaw, positions: ArrayLike | None = None
    ) -> str: ...
    def __len__(self) -> int: ...

def generate(
    geometry: Literal["rect", "annulus"] = "rect",
    width: float = 70.0,
    height: float = 70.0,
    inner: float = 2.0,
    outer: float = 110.0,
    z: float = 12.0,
    seed: int = 1,
) -> Network: ...
def read_network(path: str | os.PathLike[str]) -> Network: ...
def write_network(network: Network, path: str | os.PathLike[str]) -> None: ...
def _rebuild_cell(
    model: Model,
    contraction: float | None,
    traction: float | None,
    outer: float | None,
    points: int,
    r_max: float,
    far_start: float,
    rtol: float,
) -> Cell: ...
def _panic(message: str, detach: bool = False) -> None: ...
