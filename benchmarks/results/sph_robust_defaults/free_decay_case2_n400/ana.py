import re, subprocess, sys, math
def col(f, name):
    txt = subprocess.run(["h5dump", "-d", "/omega_00/" + name, f], capture_output=True, text=True).stdout
    body = txt.split("DATA {", 1)[1].split("}", 1)[0]
    return [float(v) for v in re.findall(r"[-+0-9.eE]+(?=[,\s])", re.sub(r"\(\d+\):", " ", body))]
for sh in ["lind", "none"]:
    f = "o_%s/forced.h5" % sh
    t = col(f, "t"); y = col(f, "tank_sph_liquid_centre_y")
    # successive extrema of y
    ext = []
    for i in range(1, len(y)-1):
        if (y[i]-y[i-1])*(y[i+1]-y[i]) < 0: ext.append((t[i], y[i]))
    amps = [abs(e[1]) for e in ext]
    per = [2*(ext[k+1][0]-ext[k][0]) for k in range(len(ext)-1)]
    print(sh, "extrema |y| (mm):", " ".join("%.3f" % (1000*a) for a in amps[:16]))
    print(sh, "half-period x2 (s):", " ".join("%.3f" % p for p in per[:12]))
