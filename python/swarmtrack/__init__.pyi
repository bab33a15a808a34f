# Type stubs of the swarmtrack package (docs/python.md). The compiled core
# swarmtrack._core is private; its public values are typed in the modules below.
from . import association as association
from . import channel as channel
from . import env as env
from . import planning as planning
from . import power as power
from . import spaces as spaces
from .commandline import cli as cli
from .results import read_run as read_run
from .results import sweep as sweep
from .scenario import Scenario as Scenario
from .scenario import load_scenario as load_scenario
from .simulation import Simulation as Simulation
from .variants import Variants as Variants
from .variants import register_clusterer as register_clusterer
from .variants import register_planner as register_planner
from .variants import register_power_policy as register_power_policy
from .variants import registered_clusterers as registered_clusterers
from .variants import registered_planners as registered_planners
from .variants import registered_power_policies as registered_power_policies

class ConfigError(ValueError): ...
class InternalError(RuntimeError): ...

__all__: list[str]
