"""vppsim from Python: scenarios, runs, apex return maps and sweeps.

The same library as the ``vppsim`` command line (libvppsim), with the same
units and conventions as its files: SI, angles in radians, the column names
of apex.csv, events.csv, trajectory.csv and sweep.csv (docs/conventions.md).
Bad input raises :class:`ScenarioError` with the CLI's message. A walk
through: docs/python.md.
"""

import json
import os

import numpy as np

from . import _core

ScenarioError = _core.ScenarioError
Scenario = _core.Scenario

__all__ = ["ScenarioError", "HopFailure", "Scenario", "Result", "ApexMap",
           "read_scenario", "run", "sweep", "laws", "load_plugins", "bundled_scenario"]


class HopFailure(RuntimeError):
    """A hop of an ApexMap that reached no apex: .outcome (the outcome name
    of docs/conventions.md, e.g. "fell"), .reason and .apex (the start)."""

    def __init__(self, outcome, reason, apex):
        super().__init__(f"{outcome}: {reason}")
        self.outcome = outcome
        self.reason = reason
        self.apex = apex


def _scenario_folder():
    # The bundled scenarios: next to the module in the build tree
    # (build/python/vppsim -> build/share/vppsim/scenarios), under the prefix
    # when installed (P/lib/python3/dist-packages/vppsim -> P/share/...).
    here = os.path.dirname(os.path.abspath(__file__))
    for up in (2, 4):
        folder = os.path.join(here, *([os.pardir] * up), "share", "vppsim", "scenarios")
        if os.path.isdir(folder):
            return os.path.realpath(folder)
    return None


def bundled_scenario(name):
    """The path of a scenario bundled with vppsim, e.g.
    bundled_scenario("tslip-fig6-vppc-fp.xml")."""
    folder = _scenario_folder()
    if folder is None:
        raise FileNotFoundError("the bundled scenarios are not installed next to the vppsim module")
    return os.path.join(folder, name)


def _path_of(path):
    # A bare file name that is not in the current folder names a bundled
    # scenario, so that run("tslip-fig6-vppc-fp.xml") works anywhere.
    path = os.fspath(path)
    if os.sep not in path and not os.path.exists(path):
        folder = _scenario_folder()
        if folder is not None and os.path.isfile(os.path.join(folder, path)):
            return os.path.join(folder, path)
    return path


def _override_text(key, value):
    # The text of --set path@attr=value: numbers in the shortest form that
    # reads back as the same double; strings as written ("10deg").
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, (int, np.integer)):
        text = str(int(value))
    elif isinstance(value, (float, np.floating)):
        text = repr(float(value))
    else:
        text = str(value)
    return f"{key}={text}"


def read_scenario(path, set=None):
    """Reads and validates a scenario file, as `vppsim validate` does.

    set: overrides {"path@attr": value}, as --set path@attr=value, e.g.
    {"control/leg_placement/vbla@mu": 0.3, "simulate@hops": 20,
    "initial/apex@trunk_angle": "100deg"}; numbers are SI (radians), a
    string is read with the attribute's unit rules. Raises ScenarioError,
    with .file and .line, on anything the CLI refuses.
    """
    sets = [_override_text(k, v) for k, v in (set or {}).items()]
    return _core.read_scenario(_path_of(path), sets)


def _scenario_of(scenario_or_path, set=None):
    if isinstance(scenario_or_path, Scenario):
        if set:
            raise ValueError("set= applies to a path; read_scenario(path, set=...) takes the overrides")
        return scenario_or_path
    return read_scenario(scenario_or_path, set)


def _table(columns):
    # Number columns are float arrays already; text columns become str arrays.
    return {name: (np.array(values, dtype=str) if isinstance(values, list) else values)
            for name, values in columns.items()}


class Result:
    """One run: outcome and reason (as summary.json), the tables apex,
    events and trajectory ({CSV column name: numpy array}), and summary, the
    dict of summary.json. For a <compare>, variants maps each variant's name
    to its own Result (whose summary is None), and outcome, reason and the
    tables are those of the first variant. exit_status is what `vppsim run`
    would exit with."""

    def __init__(self, run, summary, exit_status):
        self.name = run["name"]
        self.outcome = run["outcome"]
        self.reason = run["reason"]
        self.apex = _table(run["apex"])
        self.events = _table(run["events"])
        self.trajectory = _table(run["trajectory"])
        self.summary = summary
        self.exit_status = exit_status
        self.variants = {}

    def __repr__(self):
        return f"<vppsim.Result {self.name}: {self.outcome}, {len(self.apex['hop'])} apexes>"


def run(scenario_or_path, set=None, out=None, force=False):
    """Runs a scenario without a <sweep>, as `vppsim run` does, and returns
    a Result.

    Nothing is written unless out names a folder: then the CLI's files go
    there (summary.json, the CSV files, the plots when <output plots> says
    so), through the same output folder rules (an existing folder with
    files is refused unless force). A run that falls returns its outcome; it
    raises only on bad input (ScenarioError).
    """
    scenario = _scenario_of(scenario_or_path, set)
    raw = _core.run(scenario, "" if out is None else os.fspath(out), force)
    summary = json.loads(raw["summary_json"])
    runs = [Result(r, None, raw["exit_status"]) for r in raw["runs"]]
    result = runs[0]
    result.summary = summary
    if scenario.variants:
        result.variants = {r.name: r for r in runs}
    return result


class ApexMap:
    """The apex return map S_{k+1} = F(S_k) of the scenario's hopper, built
    once and reused by every call (one hop each, nothing written).

    S is the apex vector of docs/conventions.md: TSLIP [y, phi, vx, phidot],
    XTSLIP [y, phi_leg, phi, vx, phi_leg_rate, phidot] (names: .names), in
    m, rad, m/s, rad/s. The map is integrated at <analysis accuracy> on the
    <simulate> engine, with the laws the study runs (a VPPC-LQR without a
    gain is designed first; a failed design raises RuntimeError), as the
    stability analysis does.

    F(S) returns the next apex as a numpy array and raises HopFailure when
    the hop reaches no apex; F.hop(S) returns (next or None, outcome,
    reason, hop_time) and never raises for a failed hop.
    """

    def __init__(self, scenario_or_path, set=None):
        self.scenario = _scenario_of(scenario_or_path, set)
        self._map = _core.ReturnMap(self.scenario)
        self.names = list(self.scenario.apex_names)

    def __call__(self, S):
        step = self._map.hop(S)
        if not step["ok"]:
            raise HopFailure(step["outcome"], step["reason"], np.array(S, dtype=float))
        return step["next"]

    def hop(self, S):
        """(next apex or None, outcome, reason, hop time in s)."""
        step = self._map.hop(S)
        return step["next"], step["outcome"], step["reason"], step["hop_time"]

    def jacobian(self, S):
        """dF/dS at S by central differences with the stability analysis's
        steps (<stability steps>, default 1e-4 each); raises RuntimeError
        when one of the hops fails."""
        return self._map.jacobian(S)

    def fixed_point(self):
        """The scenario's stability analysis: Newton from <analysis
        fixed_point> (or the hop in place), then the Jacobian and its
        eigenvalues. A dict: point, jacobian, eigenvalues (complex, largest
        magnitude first), lambda_max, residual; raises RuntimeError when
        there is no fixed point."""
        r = self._map.fixed_point()
        if not r["ok"]:
            raise RuntimeError("no fixed point: " + r["failure"])
        return {"point": r["point"], "jacobian": r["jacobian"],
                "eigenvalues": r["eigen_real"] + 1j * r["eigen_imag"],
                "lambda_max": r["lambda_max"], "residual": r["residual"]}

    @property
    def start(self):
        """Where fixed_point() starts its search."""
        return self._map.start

    @property
    def hops(self):
        """Hops run by this map so far."""
        return self._map.hops


def sweep(scenario_or_path, threads=0, set=None):
    """Runs the <sweep> of a scenario, as `vppsim sweep` does but without a
    journal or files, and returns the table of sweep.csv: its columns in
    order (variant, the axes by path, outcome, the metrics, reason), a
    failed point's metrics NaN. A pandas DataFrame when pandas is
    installed, else a dict of numpy arrays. threads 0: the scenario's
    <sweep threads>, and if that is 0 every core; the numbers do not depend
    on it."""
    raw = _core.sweep(_scenario_of(scenario_or_path, set), threads)
    table = _table(raw["table"])
    try:
        import pandas
    except ImportError:
        return table
    return pandas.DataFrame(table)


def load_plugins(paths=(), search_path=None):
    """Loads plugin laws (docs/plugins.md) as `vppsim --plugin PATH` does:
    each library of paths (a failure raises ScenarioError), then the *.so
    files of search_path's folders (':'-separated; default: the
    VPPSIM_PLUGIN_PATH variable; one that fails is skipped). Call it once,
    before reading any scenario. Returns the lines the CLI prints on stderr,
    what was loaded and what skipped and why."""
    if search_path is None:
        search_path = os.environ.get("VPPSIM_PLUGIN_PATH", "")
    return _core.load_plugins([os.fspath(p) for p in paths], search_path)


def laws():
    """The catalogue `vppsim list` prints, as data: a list of slots, each
    {"slot", "default", "required", "laws"}, each law {"name", "summary",
    "models", "params"}, each parameter {"name", "unit", "default", "range",
    "min", "max", "list", "optional", "required", "meaning"} (SI; range as
    `vppsim list` writes it, angles there in degrees)."""
    return json.loads(_core.catalogue_json())
