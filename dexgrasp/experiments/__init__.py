"""The generic experiment runner, independent of what an experiment simulates.

An experiment is a YAML file (``experiments/*.yaml``) naming an experiment *kind*; a kind
(:class:`ExperimentKind`, registered with :func:`register`) says how to split it into trials,
run one trial, summarize the records and plot them. :func:`run_experiment` validates the file
(:func:`load_config`), runs the trials in parallel into a run directory and writes the report.
See :mod:`.registry` for the kind contract, :mod:`.schema` for the file format and
:mod:`.runner` for the run directory.
"""

from dexgrasp.experiments.registry import (
    REQUIRED,
    ExperimentKind,
    TrialSpec,
    get_kind,
    known_kinds,
    register,
    trial_seed,
)
from dexgrasp.experiments.runner import RunResult, read_trials, run_experiment
from dexgrasp.experiments.schema import (
    ExperimentConfigError,
    experiment_json_schema,
    load_config,
    load_hand_spec,
    write_json_schema,
)

__all__ = ["REQUIRED", "ExperimentKind", "TrialSpec", "register", "get_kind", "known_kinds",
           "trial_seed", "RunResult", "run_experiment", "read_trials", "ExperimentConfigError",
           "load_config", "load_hand_spec", "experiment_json_schema", "write_json_schema"]
