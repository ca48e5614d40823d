"""clothsim on runs that cannot go on (issue 16's four cases, 65 x 65 as found):
each ends with exit status 1 within a second of CPU time, one clear message
naming the problem, and none of VTK's pipeline dumps; a series that fails
mid-way keeps the frames written before the failure listed in its .pvd.
CPU time (user + sys) rather than wall time: under a parallel ctest the wall
clock measures the neighbours; the 20 s wall limit still catches a hang."""
import os
import resource
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ElementTree

clothsim = sys.argv[1]
failures = []
COMMON = ["--scene", "hanging", "--resolution", "65", "65", "--duration", "0.01", "--output-interval", "0.01"]


def address_space_limit(limit_bytes):
    return lambda: resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))


def run(name, arguments, expected, limit=None):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    try:
        done = subprocess.run([clothsim] + COMMON + arguments, capture_output=True, text=True, timeout=20,
                              preexec_fn=limit)
    except subprocess.TimeoutExpired:
        failures.append("%s: still running after 20 s" % name)
        return
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    print("%s: exit %d, %.2f s CPU, %.2f s wall: %s" % (name, done.returncode, cpu, wall,
                                                      done.stderr.strip().splitlines()[:1]))
    if done.returncode != 1:
        failures.append("%s: exit status %d, not 1\n%s" % (name, done.returncode, done.stderr))
    if cpu > 1.0:
        failures.append("%s: %.2f s of CPU before the error (more than a second)" % (name, cpu))
    if expected not in done.stderr:
        failures.append("%s: the message does not say %r:\n%s" % (name, expected, done.stderr))
    if "vtkExecutive" in done.stderr or "returned failure for request" in done.stderr:
        failures.append("%s: VTK's pipeline dump is printed:\n%s" % (name, done.stderr))
    if done.stderr.count("error:") != 1:
        failures.append("%s: %d error lines, not one:\n%s" % (name, done.stderr.count("error:"), done.stderr))
    return done


run("--threads 100000", ["--no-output", "--threads", "100000"], "the thread count must be between 1 and 1024")
run("--resolution 3000 3000 under a 4 GB address space",
    ["--no-output", "--resolution", "3000", "3000"], "Resolution 3000 x 3000 (9000000 particles) needs about 73.7 GB",
    limit=address_space_limit(4 * 1024 ** 3))
run("--gravity 0 0 1e30 --no-output", ["--no-output", "--gravity", "0", "0", "1e30", "--threads", "1"],
    "no time step can resolve the motion")
with tempfile.TemporaryDirectory() as folder:
    pvd = os.path.join(folder, "x.pvd")
    run("--gravity 0 0 1e30 --output", ["--output", pvd, "--gravity", "0", "0", "1e30", "--threads", "1"],
        "no time step can resolve the motion")
    if os.path.exists(pvd):
        failures.append("a run refused at the start wrote %s" % pvd)


def frames_listed(pvd):
    return [e.get("timestep") for e in ElementTree.parse(pvd).getroot().findall("./Collection/DataSet")]


# A series that fails mid-way (the strain diverges within 0.01 s) keeps the
# frames before the failure, listed in its .pvd and readable.
with tempfile.TemporaryDirectory() as folder:
    pvd = os.path.join(folder, "x.pvd")
    done = subprocess.run([clothsim] + COMMON + ["--output-interval", "0.005", "--gravity", "0", "0", "1e10",
                                                 "--output", pvd, "--threads", "1", "--quiet"],
                          capture_output=True, text=True, timeout=60)
    listed = frames_listed(pvd) if os.path.exists(pvd) else []
    print("mid-series failure: exit %d, frames listed %r" % (done.returncode, listed))
    if done.returncode != 1 or "diverged" not in done.stderr:
        failures.append("the diverging series: exit %d:\n%s" % (done.returncode, done.stderr))
    if not listed or "0.01" in listed:
        failures.append("the diverging series lists %r: the frames before the failure, not the failed one" % listed)
    for k in range(len(listed)):
        frame = os.path.join(folder, "x", "x_0_%d.vtp" % k)
        if not os.path.exists(frame) or os.path.getsize(frame) < 1000:
            failures.append("frame %s is missing or empty" % frame)

if failures:
    sys.exit("\n".join(failures))
print("all four runs end with one clear error within a second")
