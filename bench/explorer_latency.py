"""How long the arm explorer takes from an input event to the redrawn numbers and 3-D frame.

Writes the standalone explorer (``chain3dof explore``, every slider) to a temporary folder,
opens it from disk in headless Chromium at 1280 x 900 and presses the arrow keys on the
θ₂ slider, as a reader would.  For each key press it measures, in the page, from the
``keydown`` event's time stamp to the moment after the explorer's ``input`` handler has run
(the kernel, the 30 bars, the pose, meshcat's render of the frame), the page's layout of the
new numbers is done, and the GPU has finished the frame (``gl.finish()``).  That is the work
an input costs before the browser can show it; the next display refresh adds up to one
frame's wait on top.

Prints the median and 95th percentile and their ratio to one frame at 60 Hz (16.7 ms; the
target is <= 1); and how long the control chapter's explorer takes to simulate one run in the
page (the move ``reach`` under computed torque, 2.5 s of motion at 1 ms steps), which is not
expected to fit in a frame: it runs once per frame while its slider moves.  Not a test: it
asserts nothing about time.

    .venv/bin/python bench/explorer_latency.py
"""

import os
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

PRESSES = 300
FRAME_MS = 1000 / 60

_INSTRUMENT = """() => {
  window.latencies = [];
  window.updates = [];
  const explorer = chain3dof.explorers[0], update = explorer.update.bind(explorer);
  explorer.update = function () {                     // the explorer's own work, alone
    const t0 = performance.now();
    update();
    updates.push(performance.now() - t0);
  };
  const gl = explorer.viewer.renderer.getContext();
  let start = null;
  window.addEventListener("keydown", (e) => { start = e.timeStamp; }, true);
  window.addEventListener("input", () => {           // bubbles here after the explorer's own
    if (start === null) return;
    document.body.offsetHeight;                       // layout of the new numbers
    gl.finish();                                      // the frame drawn, not just queued
    latencies.push(performance.now() - start);
    start = null;
  });
}"""


def measure(presses=PRESSES):
    """The latencies (ms) of ``presses`` key presses on the explorer's θ₂ slider."""
    from conftest import CHROMIUM, CHROMIUM_ARGS
    from playwright.sync_api import sync_playwright

    from chain3dof_cli.parameters import preset
    from chain3dof_cli.scene.explorer import control_config, write_explorer

    with tempfile.TemporaryDirectory() as folder, sync_playwright() as p:
        page_path = write_explorer(Path(folder) / "explorer.html", preset("offsets-loaded"))
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        page.goto(page_path.as_uri())
        page.wait_for_function("() => window.chain3dof && chain3dof.explorers && "
                               "chain3dof.explorers.length > 0")
        page.evaluate(_INSTRUMENT)
        page.locator("input[type=range][data-key=q2]").focus()
        for k in range(presses):
            page.keyboard.press("ArrowRight" if (k // 60) % 2 == 0 else "ArrowLeft")
        latencies, updates = page.evaluate("[latencies, updates]")
        runs = page.evaluate(_CONTROL_RUNS, control_config(preset("offsets-loaded"),
                                                           control="computed-torque"))
        browser.close()
    return latencies, updates, runs


_CONTROL_RUNS = """(config) => {
  const d = config.demos.reach, times = [];
  const spec = {arm: config.arm, control: "computed-torque", kp: config.kp, kd: config.kd,
                target: {start: d.start, goal: d.goal, duration: d.duration},
                q0: d.start, qd0: [0, 0, 0], duration: d.duration + config.settle};
  for (let k = 0; k < 12; k++) {
    const t0 = performance.now();
    chain3dof.simulate(spec);
    times.push(performance.now() - t0);
  }
  return times;
}"""


def _summary(name, values):
    warm = sorted(values[10:])            # the first presses compile the code paths
    median, p95 = statistics.median(warm), warm[int(0.95 * (len(warm) - 1))]
    print(f"  {name}: median {median:.2f} ms (ratio to one 60 Hz frame {median / FRAME_MS:.2f}; "
          f"target <= 1), p95 {p95:.2f} ms ({p95 / FRAME_MS:.2f}), best {warm[0]:.2f} ms")


def main():
    latencies, updates, runs = measure()
    print(f"explorer at 1280 px in headless Chromium, {len(latencies) - 10} key presses on θ₂ "
          f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores):")
    _summary("keydown -> numbers laid out and 3-D frame drawn", latencies)
    _summary("the explorer's update alone (kernel, bars, pose, render call)", updates)
    print(f"  control explorer, one in-page simulation (2.5 s of motion, 1 ms RK4 steps): "
          f"median {statistics.median(runs[2:]):.0f} ms")


if __name__ == "__main__":
    main()
