#!/usr/bin/env python3
"""Makes the measured-format crossings of datasets/ from railvbi's truth simulator.

Each dataset is a crossing of the default job's bridge (the paper's example 2, two 32 m spans)
by a vehicle whose suspension, body mass and bridge modulus differ from the nominal values of
configs/measured_example.yaml (k 1.05x, mc 0.95x, E 1.10x), with its own imperfections. The
truth's files stay out of the dataset; its noise levels and parameters go to expected.yaml.
Usage: python3 scripts/make-datasets.py [BUILD_DIR]   (default build; needs build/railvbi)
Only the Python standard library is used; the seeds make every file reproducible.
"""
import csv, math, os, random, shutil, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RAILVBI = os.path.join(ROOT, sys.argv[1] if len(sys.argv) > 1 else "build", "railvbi")
G = 9.80665
TRUTH = {"k": 1.18e6 * 1.05, "mc": 4.18e4 * 0.95, "E": 3.45e10 * 1.10}
TRUTH_SETS = [
    "vehicle.spring_front_Npm=%g" % TRUTH["k"], "vehicle.spring_rear_Npm=%g" % TRUTH["k"],
    "vehicle.body_mass_kg=%g" % TRUTH["mc"], "bridge.youngs_modulus_Pa=%g" % TRUTH["E"]]


def simulate(out, sets):
    cmd = [RAILVBI, "simulate", "--config", os.path.join(ROOT, "configs/default.yaml"),
           "--out", out]
    for s in TRUTH_SETS + sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "measurements.csv")) as f:
        rows = list(csv.DictReader(f))
    sigma = {}
    with open(os.path.join(out, "run.yaml")) as f:
        lines = f.read().split("\n")
    for i, line in enumerate(lines):
        if line.strip() == "noise_sigma:":
            for l in lines[i + 1:i + 12]:
                name, _, value = l.strip().partition(": ")
                if name in ("yc_dd_mps2", "theta_dd_radps2"):
                    sigma[name] = float(value)
    return rows, sigma


def write_expected(folder, sigma, extra):
    with open(os.path.join(folder, "expected.yaml"), "w") as f:
        f.write("# What calibrating this crossing should find: the truth's parameters and the\n"
                "# standard deviations of the noise added to the car-body channels (SI).\n")
        for name in ("k", "mc", "E"):
            f.write("%s: %.6g\n" % (name, TRUTH[name]))
        for name, value in sigma.items():
            f.write("%s_sigma: %.6g\n" % (name, value))
        for line in extra:
            f.write(line + "\n")


def bare(folder):
    """250 km/h, 5% noise, the contract's six columns, nothing else."""
    with tempfile.TemporaryDirectory() as tmp:
        rows, sigma = simulate(tmp, ["track.seed=101", "measurement.seed=102"])
    keep = ["t_s", "x_front_m", "v_mps", "a_mps2", "yc_dd_mps2", "theta_dd_radps2"]
    with open(os.path.join(folder, "crossing.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keep)
        for r in rows:
            w.writerow([r[k] for k in keep])
    write_expected(folder, sigma, [])


GAP = (700, 750)  # the records the recorder dropped (0.70 s to 0.75 s, front axle near 38 m)


def recorder(folder):
    """200 km/h, 5% noise, as a recording car writes it: its own column names and units (ms,
    g, deg/s^2, an odometer in m), a clock that samples at jittered instants (+-0.2 ms about each
    1 ms tick, stamped exactly), an odometer reading 1% long and offset (the bridge starts at
    1234.5 m on it), 0.5% of the samples spiked to 10x the channel's RMS, and a gap of 50
    records (50 ms) never written, with both axles on the first span."""
    rate = 5000.0  # simulated at 5 kHz; each sample taken at the one nearest its instant
    with tempfile.TemporaryDirectory() as tmp:
        rows, sigma = simulate(tmp, ["run.speed_kmh=200", "track.seed=201",
                                     "measurement.seed=202", "measurement.rate_hz=%g" % rate])
    rng = random.Random(203)
    n = int(math.floor((len(rows) - 1) / rate * 1000.0 + 1e-9)) + 1
    picked = []
    for k in range(n):
        t = k * 1e-3 + (rng.uniform(-0.2e-3, 0.2e-3) if k > 0 else 0.0)
        picked.append(rows[min(len(rows) - 1, int(round(t * rate)))])
    rms = {c: math.sqrt(sum(float(r[c]) ** 2 for r in picked) / len(picked))
           for c in ("yc_dd_mps2", "theta_dd_radps2")}
    spiked = set(rng.sample(range(n), int(0.005 * n)))
    with open(os.path.join(folder, "crossing.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["clock_ms", "odometer_m", "body_vert_g", "body_pitch_degps2"])
        for k, r in enumerate(picked):
            if GAP[0] <= k < GAP[1]:
                continue
            yc, th = float(r["yc_dd_mps2"]), float(r["theta_dd_radps2"])
            if k in spiked:
                yc = rng.choice((-1, 1)) * 10 * rms["yc_dd_mps2"]
                th = rng.choice((-1, 1)) * 10 * rms["theta_dd_radps2"]
            w.writerow(["%.4f" % (float(r["t_s"]) * 1e3), "%.4f" % (1234.5 + 1.01 * float(r["x_front_m"])),
                        "%.7g" % (yc / G), "%.7g" % (math.degrees(th))])
    write_expected(folder, sigma, ["odometer_scale: 1.01",
                                   "spiked_samples: %d" % len(spiked - set(range(*GAP))),
                                   "lost_samples: %d" % (GAP[1] - GAP[0])])
    with open(os.path.join(ROOT, "configs/measured_example.yaml")) as f:
        base = f.read()
    with open(os.path.join(folder, "config.yaml"), "w") as f:
        f.write("# configs/measured_example.yaml with this recorder's column names and the bridge's\n"
                "# place on its odometer (datasets/recorder_200kmh/README.md).\n")
        f.write(base)
        f.write("measurement:\n  bridge_start_x_m: 1234.5\n"
                "  allow_gaps: true  # the recorder drops records now and then\n"
                "  odometer_scale: 1.01  # from the landmark survey: the odometer reads 1% long\n"
                "  columns:\n"
                "    t_s: clock_ms\n    x_front_m: odometer_m\n"
                "    yc_dd_mps2: body_vert_g\n    theta_dd_radps2: body_pitch_degps2\n")


for name, make in (("bare_250kmh", bare), ("recorder_200kmh", recorder)):
    folder = os.path.join(ROOT, "datasets", name)
    os.makedirs(folder, exist_ok=True)
    make(folder)
    print("wrote", folder)
