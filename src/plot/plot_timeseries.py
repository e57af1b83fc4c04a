# boilcht plot OUT_DIR: PNG plots of a run's timeseries.csv into OUT_DIR/plots/ (matplotlib,
# Debian's python3-matplotlib). Only the plots whose columns the run has, and only columns with
# numbers in them (a fluid-only run carries no heater values). Embedded in the boilcht binary.
import csv
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("boilcht plot: matplotlib is missing (Debian: apt-get install python3-matplotlib)\n")
    sys.exit(1)

# column -> (axis label with unit, factor): SI as written, shown in the units a reader expects.
LABELS = {
    "time_s": ("time [s]", 1.0),
    "power_density_W_m3": ("power density [W/m³]", 1.0),
    "heater_T_max_K": ("heater T max [K]", 1.0),
    "wall_T_mean_K": ("wall T mean [K]", 1.0),
    "wall_T_max_K": ("wall T max [K]", 1.0),
    "wall_heat_flux_W_m2": ("wall heat flux [W/m²]", 1.0),
    "wall_superheat_K": ("wall superheat T_w − T_sat [K]", 1.0),
    "energy_balance_rel": ("heater energy balance (relative)", 1.0),
    "fluid_energy_balance_rel": ("fluid energy balance (relative)", 1.0),
    "system_energy_balance_rel": ("system energy balance (relative)", 1.0),
    "fluid_kinetic_energy_J_m": ("fluid kinetic energy [J/m]", 1.0),
    "fluid_particles": ("fluid particles", 1.0),
    "dt_s": ("fluid time step [s]", 1.0),
    "pressure_iterations": ("pressure iterations", 1.0),
    "max_courant": ("max MAFL Courant number", 1.0),
    "vapour_area_m2": ("vapour area [m²]", 1.0),
    "vapour_centroid_y_m": ("vapour centroid y [m]", 1.0),
    "vapour_rise_velocity_m_s": ("vapour rise velocity [m/s]", 1.0),
    "thermal_layer_thickness_m": ("thermal layer thickness [m]", 1.0),
}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, data = rows[0], {}
    for k, name in enumerate(names):
        values = []
        for r in rows[1:]:
            try:
                values.append(float(r[k]))
            except (ValueError, IndexError):
                values.append(math.nan)
        data[name] = values
    return data


def has(data, name):
    return name in data and any(math.isfinite(v) for v in data[name])


def label(name):
    return LABELS.get(name, (name, 1.0))[0]


def save(fig, out, name, written):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)


def main(run_dir):
    data = read(os.path.join(run_dir, "timeseries.csv"))
    out = os.path.join(run_dir, "plots")
    os.makedirs(out, exist_ok=True)
    t = data["time_s"]
    written = []

    if has(data, "heater_T_max_K"):
        fig, left = plt.subplots(figsize=(7, 4.5))
        left.plot(t, data["power_density_W_m3"], color="tab:red", linestyle="--", label=label("power_density_W_m3"))
        left.set_xlabel(label("time_s"))
        left.set_ylabel(label("power_density_W_m3"), color="tab:red")
        right = left.twinx()
        for name in ("heater_T_max_K", "wall_T_mean_K"):
            right.plot(t, data[name], label=label(name))
        right.set_ylabel("temperature [K]")
        right.legend(loc="upper left")
        left.set_title("power and wall temperature")
        save(fig, out, "power_and_wall_temperature.png", written)

    if has(data, "wall_superheat_K") and has(data, "wall_heat_flux_W_m2"):
        flux = data["fluid_wall_heat_flux_W_m2"] if has(data, "fluid_wall_heat_flux_W_m2") else data["wall_heat_flux_W_m2"]
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.plot(data["wall_superheat_K"], flux, marker=".")
        ax.set_xlabel(label("wall_superheat_K"))
        ax.set_ylabel(label("wall_heat_flux_W_m2"))
        ax.set_title("wall heat flux against wall superheat")
        save(fig, out, "heat_flux_vs_superheat.png", written)

    balances = [n for n in ("energy_balance_rel", "fluid_energy_balance_rel", "system_energy_balance_rel") if has(data, n)]
    balances = [n for n in balances if any(v > 0 for v in data[n] if math.isfinite(v))]
    if balances:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for n in balances:
            ax.semilogy(t, [v if v > 0 else math.nan for v in data[n]], label=label(n))
        ax.set_xlabel(label("time_s"))
        ax.set_ylabel("|residual| / largest term")
        ax.legend()
        ax.set_title("energy balance")
        save(fig, out, "energy_balance.png", written)

    fluid = [n for n in ("fluid_kinetic_energy_J_m", "dt_s", "fluid_particles", "pressure_iterations", "max_courant",
                         "vapour_area_m2", "vapour_centroid_y_m", "vapour_rise_velocity_m_s",
                         "thermal_layer_thickness_m") if has(data, n)]
    # A column that never leaves 0 (the Courant number of Lagrangian motion) says nothing.
    fluid = [n for n in fluid if any(v != 0 for v in data[n] if math.isfinite(v))]
    if fluid:
        cols = 2
        rows = (len(fluid) + 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(10, 2.8 * rows), squeeze=False)
        for ax, n in zip(axes.flat, fluid):
            # Row 0 is the initial state: no step has been taken, dt_s and iterations are 0 there.
            start = 1 if n in ("dt_s", "pressure_iterations", "max_courant") and len(t) > 1 else 0
            ax.plot(t[start:], data[n][start:])
            ax.set_xlabel(label("time_s"))
            ax.set_ylabel(label(n))
            ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 3))
        for ax in list(axes.flat)[len(fluid):]:
            ax.axis("off")
        save(fig, out, "fluid.png", written)

    for path in written:
        print(path)
    return 0 if written else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
