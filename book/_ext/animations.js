// The book's 3-D animations wait for the page (book/_ext/animations.py): each frame's page
// and meshcat's 0.9 MB viewer start loading only after the chapter itself has loaded, and
// then only as the reader comes within half a screen of the frame, so the text and its
// formulas are ready to read first.
//
// Once a frame's page is in, the frame is sized to it: its 3-D pane as tall as the motion
// needs at the frame's width (data-aspect, the motion's width over its height as the camera
// sees it), within MIN_PANE and MAX_PANE of the width and at most MAX_HEIGHT px, and the
// torque chart below it whole; again when the window's width changes.  A wide motion then
// leaves no empty band above the chart, and a tall one is not squeezed into a short pane.
const MIN_PANE = 0.5, MAX_PANE = 1.0, MAX_HEIGHT = 420;
const sizeFrame = frame => {
  const chart = frame.contentDocument && frame.contentDocument.getElementById("torques");
  const aspect = Number(frame.dataset.aspect);
  if (!chart || !(aspect > 0)) return;
  const width = frame.clientWidth;
  const pane = Math.min(Math.max(width / aspect, MIN_PANE * width), MAX_PANE * width, MAX_HEIGHT);
  const border = frame.offsetHeight - frame.clientHeight;
  // measured again until it holds (three passes at most): a frame first too short for its
  // chart scrolls, and the scroll bar made the chart narrower, so taller, than once it fits
  for (let pass = 0; pass < 3; pass++) {
    const height = `${Math.round(pane + chart.offsetHeight + border)}px`;
    if (frame.style.height === height) break;
    frame.style.height = height;
  }
  frame.dataset.sized = "true";
};
window.addEventListener("load", () => {
  const frames = [...document.querySelectorAll("iframe.arm-animation[data-src]")];
  const start = frame => {
    frame.addEventListener("load", () => sizeFrame(frame));
    frame.src = frame.dataset.src;
    frame.removeAttribute("data-src");
  };
  let width = window.innerWidth;
  window.addEventListener("resize", () => {
    if (window.innerWidth === width) return;
    width = window.innerWidth;
    document.querySelectorAll("iframe.arm-animation[src]").forEach(sizeFrame);
  });
  if (!("IntersectionObserver" in window)) { frames.forEach(start); return; }
  const near = new IntersectionObserver(entries => entries.forEach(entry => {
    if (entry.isIntersecting) { near.unobserve(entry.target); start(entry.target); }
  }), {rootMargin: "50% 0px"});
  frames.forEach(frame => near.observe(frame));
});
