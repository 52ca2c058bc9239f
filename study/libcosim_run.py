"""A study/coupling.py Case in libcosim, a compiled master: the execution
of an SSP file with the case's values as its components' initial
values."""

from coupling import track_integers, track_switches


def ssp_values(case):
    """Every parameter of `case` as the values of an SSP's components
    ("track.<name>", "vehicle.<name>"), without solver.dt, which comes
    from the SSP's own bindings."""
    values = {f"track.{k}": v for k, v in case.track_parameters().items()}
    values.update({f"track.{k}": v for k, v in track_switches(case).items()})
    values.update({f"track.{k}": v for k, v in track_integers(case).items()})
    values.update({f"vehicle.{k}": v for k, v in case.vehicle_parameters().items()})
    return {k: v for k, v in values.items() if not k.endswith(".solver.dt")}


def execution(ssp, values):
    """libcosim's execution of the SSP file `ssp` with `values` (as from
    `ssp_values`) set as initial values. Returns the execution, the slave
    index by component name and the value references by component and
    variable name."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
    run = CosimExecution.from_ssp_file(str(ssp))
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
