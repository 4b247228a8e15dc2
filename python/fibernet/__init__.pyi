"""Type stubs of `fibernet` (the names of `fibernet._core`)."""

from ._core import Cell as Cell
from ._core import CellCurve as CellCurve
from ._core import CellFields as CellFields
from ._core import CellPoint as CellPoint
from ._core import FarFieldCurve as FarFieldCurve
from ._core import FiberError as FiberError
from ._core import Figure as Figure
from ._core import Limits as Limits
from ._core import LinearLaw as LinearLaw
from ._core import Model as Model
from ._core import NearLock as NearLock
from ._core import Network as Network
from ._core import PaperLaw as PaperLaw
from ._core import RheometerPoint as RheometerPoint
from ._core import SaenopyLaw as SaenopyLaw
from ._core import SmallStretchSeries as SmallStretchSeries
from ._core import StressState as StressState
from ._core import UniaxialPoint as UniaxialPoint
from ._core import __version__ as __version__
from ._core import far_field as far_field
from ._core import figures as figures
from ._core import generate as generate
from ._core import read_network as read_network
from ._core import write_network as write_network
from ._core import limits as limits
from ._core import topics as topics
