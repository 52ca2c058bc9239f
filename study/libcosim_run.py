"""A study/coupling.py Case in libcosim, a compiled master: the execution
of an SSP file with the case's values as its components' initial
values."""

from coupling import track_integers, track_switches


def ssp_values(case):
    """Every parameter of `case` as the values of an SSP's components
    ("track.<name>", "vehicle.<name>"), solver.dt included: a master
    that runs them steps with h = `case.dt` (`recorded_run`'s `step`),
    since the contact pair is coupled at h = solver.dt."""
    values = {f"track.{k}": v for k, v in case.track_parameters().items()}
    values.update({f"track.{k}": v for k, v in track_switches(case).items()})
    values.update({f"track.{k}": v for k, v in track_integers(case).items()})
    values.update({f"vehicle.{k}": v for k, v in case.vehicle_parameters().items()})
    return values


def execution(ssp, values, step=None):
    """libcosim's execution of the SSP file `ssp` with `values` (as from
    `ssp_values`) set as initial values, stepping h = `step` s (None: the
    SSP's own step). Returns the execution, the slave
    index by component name and the value references by component and
    variable name."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
    run = CosimExecution.from_ssp_file(str(ssp), step_size=None if step is None else nanoseconds(step))
    index = {s.name.decode(): s.index for s in run.slave_infos()}
    refs = {name: {v.name.decode(): v.reference for v in run.slave_variables(i)} for name, i in index.items()}
    for full_name, value in values.items():
        component, name = full_name.split(".", 1)
        args = {"slave_index": index[component], "variable_reference": refs[component][name], "value": value}
        if isinstance(value, bool):
            run.boolean_initial_value(**args)
        elif isinstance(value, int):
            run.integer_initial_value(**args)
        else:
            run.real_initial_value(**args)
    return run, index, refs


def nanoseconds(step):
    """A step, s, as libcosim's whole nanoseconds; raises where it is not
    one."""
    ns = round(step * 1e9)
    if ns < 1 or abs(ns - step * 1e9) > 1e-6 * ns:
        raise ValueError(f"step {step!r} s: libcosim steps in whole nanoseconds, at least 1 ns")
    return ns


def recorded_run(ssp, values, signals, steps, step=None):
    """`steps` steps of h = `step` s (None: the SSP's own step) of the SSP
    file `ssp` with `values` (as from `ssp_values`), recording `signals`,
    (component, variable) pairs, at every step. Returns the wall time of the set-up and the steps, s, the
    sample times, s, and each signal's samples by variable name, as numpy
    arrays; raises where libcosim does not record a signal or the run
    fails."""
    import time

    import numpy as np
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    start = time.perf_counter()
    run, index, refs = execution(ssp, values, step)
    log_output_level(CosimLogLevel.ERROR)
    series = CosimObserver.create_time_series(buffer_size=steps + 1)
    run.add_observer(observer=series)
    for component, name in signals:
        if not series.start_time_series(index[component], refs[component][name], CosimVariableType.REAL):
            raise RuntimeError(f"libcosim does not record {component}.{name}")
    if not run.step(step_count=steps):
        raise RuntimeError("the run failed")
    wall = time.perf_counter() - start
    history = {}
    for component, name in signals:
        times, _, samples = series.time_series_real_samples(index[component], refs[component][name],
                                                            from_step=1, sample_count=steps)
        history[name] = np.array(samples)
    return wall, np.array(times) * 1e-9, history
