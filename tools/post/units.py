"""Units of monitored quantities, for axis labels. SI throughout; 2D fields are per unit depth."""

POINT_UNITS = {"displacement": "m", "velocity": "m/s", "position": "m", "pressure": "Pa",
               "fluid_velocity": "m/s", "porosity": "-", "seepage": "m/s"}
TYPE_UNITS = {"energy": "J/m", "momentum": "N s/m", "reaction": "N/m", "leak_rate": "m^2/s", "force": "N/m",
              "pressure_difference": "Pa"}
# The contact broker's monitors per interface (config/contact_monitors.hpp).
CONTACT_UNITS = {"force": "N/m", "peak_pressure": "Pa", "active_nodes": "-", "active_width": "m",
                 "pressure_spread": "-", "pore_offset": "Pa", "effective_force": "N/m"}


def monitor_unit(spec):
    """The unit of a case monitor: its `unit:` if given, else from type and quantity, with the
    scale named when one is applied (the unit of 2*F/(rho U^2 D) is not the force's)."""
    if spec.get("unit"):
        return str(spec["unit"])
    base = POINT_UNITS.get(spec.get("quantity", "displacement"), "?") if spec.get("type") == "point" \
        else TYPE_UNITS.get(spec.get("type"), "?")
    scale = spec.get("scale", 1)
    if scale in (1, 1.0, "1"):
        return base
    return f"{base} x {scale}"


def monitor_units(case):
    """{monitor column name: unit} for a run: the case's monitors and the broker's."""
    units = {m["name"]: monitor_unit(m) for m in case.get("monitors") or [] if "name" in m}
    for i in case.get("interfaces") or []:
        if i.get("type") == "contact" and "name" in i:
            for k, u in CONTACT_UNITS.items():
                units[f"{i['name']}_{k}"] = u
    return units


def label(name, unit):
    return f"{name} [{unit}]" if unit else name
