// The book's 3-D animations wait for the page (book/_ext/animations.py): each frame's page
// and meshcat's 0.9 MB viewer start loading only after the chapter itself has loaded, and
// then only as the reader comes within half a screen of the frame, so the text and its formulas are ready to
// read first.
window.addEventListener("load", () => {
  const frames = [...document.querySelectorAll("iframe.arm-animation[data-src]")];
  const start = frame => { frame.src = frame.dataset.src; frame.removeAttribute("data-src"); };
  if (!("IntersectionObserver" in window)) { frames.forEach(start); return; }
  const near = new IntersectionObserver(entries => entries.forEach(entry => {
    if (entry.isIntersecting) { near.unobserve(entry.target); start(entry.target); }
  }), {rootMargin: "50% 0px"});
  frames.forEach(frame => near.observe(frame));
});
