"""Pictures of nodal fields from the HDF5 results: the ones a case asks for (`plots:` of type
fields), and by default the final state of every body: solids and layers on their deformed
mesh coloured by the displacement magnitude, fluids by velocity magnitude and pressure where
there is fluid."""
import os
import xml.etree.ElementTree as ET

from .figures import plt


def read_xdmf_steps(path):
    """(time, HDF5 group) of each step of a participant's temporal collection."""
    steps = []
    for grid in ET.parse(path).getroot().iter("Grid"):
        time = grid.find("Time")
        attr = grid.find("Attribute/DataItem")
        if time is not None and attr is not None:
            steps.append((float(time.get("Value")), attr.text.strip().split(":")[1].rsplit("/", 1)[0]))
    return steps


def triangulation(h5, group, scale, stretch=1.0):
    import matplotlib.tri as mtri

    xy = h5["mesh/geometry"][:, :2].copy()
    if group + "/displacement" in h5:
        xy += h5[group + "/displacement"][:, :2]
    quads = h5["mesh/topology"][:]
    triangles = [[q[0], q[1], q[2]] for q in quads] + [[q[0], q[2], q[3]] for q in quads]
    return mtri.Triangulation(xy[:, 0] * scale, xy[:, 1] * scale * stretch, triangles), len(quads)


def length_scale(h5):
    """Millimetres for bodies below 0.1 m across, else metres."""
    xy = h5["mesh/geometry"][:, :2]
    extent = max(xy[:, 0].max() - xy[:, 0].min(), xy[:, 1].max() - xy[:, 1].min())
    return (1e3, "mm") if extent < 0.1 else (1.0, "m")


def draw(written, h5, group, fields, title, name, stretch=1.0):
    import numpy as np

    scale, unit = length_scale(h5)
    tri, n_quads = triangulation(h5, group, scale, stretch)
    mask = None
    if group + "/fluid_fraction" in h5:  # cells without fluid are not drawn
        frac = h5[group + "/fluid_fraction"][:]
        mask = np.concatenate([frac <= 0, frac <= 0])
        tri.set_mask(mask)
    # panels shaped like the body (stretched as asked), so that a tall body is not a sliver
    extent = tri.x.max() - tri.x.min(), tri.y.max() - tri.y.min()
    aspect = extent[1] / max(extent[0], 1e-300)
    width = 7.0 if aspect <= 1 else max(2.5, 7.0 / aspect)
    height = min(6.0, max(1.2, width * aspect))
    fig, axes = plt.subplots(len(fields), 1, figsize=(width + 2.2, 0.9 + (height + 0.9) * len(fields)),
                             squeeze=False)
    for ax, (field, what) in zip(axes[:, 0], fields):
        v = h5[group + "/" + field][:]
        if v.ndim == 2:
            v = np.linalg.norm(v[:, :2], axis=1)
        pc = ax.tripcolor(tri, v, shading="gouraud", cmap="viridis")
        fig.colorbar(pc, ax=ax, label=what)
        ax.set_aspect("equal" if stretch == 1 else "auto")
        ax.set_xlabel(f"x [{unit}]")
        ax.set_ylabel(f"y [{unit}] x {stretch:g}" if stretch != 1 else f"y [{unit}]")
        ax.set_title(f"{title}: {what}")
    written.save(fig, name, title)


FIELD_UNITS = {"displacement": "|u| [m]", "velocity": "|v| [m/s]", "pressure": "p [Pa]",
               "porosity": "porosity [-]", "von_mises": "von Mises stress [Pa]", "J": "J [-]",
               "fluid_fraction": "fluid fraction [-]"}


def field_label(field):
    return FIELD_UNITS.get(field, field)


def plot_case_fields(run, written, spec):
    import h5py  # only needed for these plots

    body = spec["body"]
    xdmf = os.path.join(run, "results", body + ".xdmf")
    if not os.path.exists(xdmf):
        return
    steps = read_xdmf_steps(xdmf)
    with h5py.File(os.path.join(run, "results", body + ".h5"), "r") as h5:
        for t in spec["times"]:
            done = [s for s in steps if s[0] <= t + 1e-9]
            if not done:
                continue
            t_out, group = done[-1]
            fields = [(f, field_label(f)) for f in spec["fields"]]
            draw(written, h5, group, fields, f"{body} at t = {t_out:g} s", f"{spec['name']}_t{t:g}.png",
                 spec.get("stretch", 1))


def plot_final_states(run, written, case):
    """The final state of each body of the base run (study variants are left to ParaView)."""
    import h5py

    kinds = {b.get("name"): b.get("type") for b in case.get("bodies") or []}
    for body, kind in kinds.items():
        xdmf = os.path.join(run, "results", f"{body}.xdmf")
        if not os.path.exists(xdmf):
            continue
        steps = read_xdmf_steps(xdmf)
        if not steps:
            continue
        t_out, group = steps[-1]
        with h5py.File(os.path.join(run, "results", f"{body}.h5"), "r") as h5:
            if kind == "fluid":
                fields = [f for f in ("velocity", "pressure") if group + "/" + f in h5]
            else:
                fields = [f for f in ("displacement", "pressure", "von_mises") if group + "/" + f in h5
                          and h5[group + "/" + f].shape[0] == h5["mesh/geometry"].shape[0]]
            if fields:
                draw(written, h5, group, [(f, field_label(f)) for f in fields],
                     f"{body} at t = {t_out:g} s" + (" (deformed)" if kind != "fluid" else ""), f"{body}_final.png")
