import re, subprocess, sys, math
def col(f, name):
    txt = subprocess.run(["h5dump", "-d", "/omega_00/" + name, f], capture_output=True, text=True).stdout
    body = txt.split("DATA {", 1)[1].split("}", 1)[0]
    return [float(v) for v in re.findall(r"[-+0-9.eE]+(?=[,\s])", re.sub(r"\(\d+\):", " ", body))]
f = sys.argv[1]; w = float(sys.argv[2]); T = 2*math.pi/w
t = col(f, "t")
for name in ["tank_sph_moment_force", "tank_sph_moment_kinematic"]:
    m = col(f, name)
    # first harmonic over the last 3 periods
    t1 = t[-1]; sel = [(a, b) for a, b in zip(t, m) if a >= t1 - 3*T - 1e-9]
    s = sum(b*math.sin(w*a) for a, b in sel); c = sum(b*math.cos(w*a) for a, b in sel); n = len(sel)
    A = 2/n*math.hypot(s, c); eps = math.degrees(math.atan2(-c, s))
    print(name, "amp %.4f phase %.1f" % (A, eps))
