/* Where a meshcat camera stands to show what moves as large as it fits: the camera looks
   along a chosen direction (view.forward, with view.right and view.up across its picture)
   from the nearest place where everything is inside all four side planes of its view, with a
   margin; called again whenever the camera's aspect changes.

   What is framed is given by its support: support(side, a) is how far it reaches, from
   view.centre, along the unit normal of the side plane tilted by the angle a (rad) from the
   viewing direction, cos(a) s - sin(a) f, with s the side's direction (right, -right, up, -up)
   and f forward.  A camera at centre + x right + y up - d f holds it when, at the half field
   a of each direction, support(right, a) <= x cos(a) + d sin(a) and
   support(left, a) <= -x cos(a) + d sin(a) (likewise up and down): the nearest such d, and the
   x, y midway.  An animation's support is tabulated by the package
   (chain3dof_cli.scene.animation.framing); the explorer's comes from spheres (explorer.js). */
window.chain3dofFraming = (function () {
  "use strict";
  const DEGREE = Math.PI / 180;
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

  /* A support tabulated at whole degrees (table[side][i] at i degrees).  Between two entries
     it is read with the bound that holds for any support function, which is sublinear: at a
     between a0 and a1, sin(a1 - a) h(a0) + sin(a - a0) h(a1) over sin(a1 - a0), never less
     than the true one. */
  function fromTable(table) {
    return function (side, a) {
      const h = table[side];
      const i = Math.max(0, Math.min(Math.floor(a / DEGREE), h.length - 2));
      const a0 = i * DEGREE, a1 = a0 + DEGREE;
      return (Math.sin(a1 - a) * h[i] + Math.sin(a - a0) * h[i + 1]) / Math.sin(DEGREE);
    };
  }

  /* The support of spheres {centre: [x, y, z], radius} (in the view's frame). */
  function fromSpheres(view, spheres) {
    const toward = {right: view.right, up: view.up};
    return function (side, a) {
      const s = toward[side] || toward[side === "left" ? "right" : "up"];
      const sign = side === "left" || side === "down" ? -1 : 1;
      let most = -Infinity;
      for (const sphere of spheres) {
        const offset = [0, 1, 2].map((i) => sphere.centre[i] - view.centre[i]);
        most = Math.max(most, Math.cos(a) * sign * dot(offset, s) -
                              Math.sin(a) * dot(offset, view.forward) + sphere.radius);
      }
      return most;
    };
  }

  /* Place viewer's camera and its orbit's centre, its vertical field of view set to fov
     (degrees): the margin is the largest normalised device coordinate (1 at the view's edge)
     anything framed may reach. */
  function fit(viewer, view, support, margin, fov) {
    const camera = viewer.camera;
    if (camera.fov !== fov) { camera.fov = fov; camera.updateProjectionMatrix(); }
    const tangent = Math.tan(camera.fov * DEGREE / 2);
    const across = Math.atan(margin * tangent * camera.aspect), down = Math.atan(margin * tangent);
    const right = support("right", across), left = support("left", across);
    const up = support("up", down), low = support("down", down);
    const distance = Math.max((right + left) / (2 * Math.sin(across)),
                              (up + low) / (2 * Math.sin(down)));
    const x = (right - left) / (2 * Math.cos(across)), y = (up - low) / (2 * Math.cos(down));
    const aim = [0, 1, 2].map((i) => view.centre[i] + x * view.right[i] + y * view.up[i]);
    camera.position.set(...aim.map((v, i) => v - distance * view.forward[i]));
    viewer.controls.target.set(...aim);
    viewer.controls.update();
    return distance;
  }

  return {fromTable: fromTable, fromSpheres: fromSpheres, fit: fit};
})();
