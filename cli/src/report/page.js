// Scenario playback: a time slider over the samples embedded in each playback figure moves
// the drawn arm and shows the time, the phase, the swing angle and the brake. Plain
// JavaScript, no library; without it the figure shows the arm at the last sample.
"use strict";
for (const figure of document.querySelectorAll("figure.playback")) {
  const data = JSON.parse(figure.querySelector("script.samples").textContent);
  const svg = figure.querySelector("svg");
  const area = svg.querySelector("g.layout rect.data");
  const [x0, x1] = area.dataset.x.split(" ").map(Number);
  const [y0, y1] = area.dataset.y.split(" ").map(Number);
  const left = Number(area.getAttribute("x")), top = Number(area.getAttribute("y"));
  const sx = Number(area.getAttribute("width")) / (x1 - x0);
  const sy = Number(area.getAttribute("height")) / (y1 - y0);
  const pixel = (x, y) => [left + (x - x0) * sx, top + (y1 - y) * sy];
  const links = svg.querySelector("polyline.arm");
  const joints = svg.querySelectorAll("circle.joint");
  const hand = svg.querySelector("circle.hand");
  const slider = figure.querySelector("input[type=range]");
  const play = figure.querySelector("button");
  const readout = figure.querySelector("output");
  const show = (k) => {
    const frame = data.frames[k];
    const points = [];
    for (let j = 0; j < frame.length; j += 2) points.push(pixel(frame[j], frame[j + 1]));
    links.setAttribute("points", points.map((p) => p.join(",")).join(" "));
    links.setAttribute("stroke", data.braked[k] ? data.colours.locked : data.colours.free);
    joints.forEach((c, j) => { c.setAttribute("cx", points[j][0]); c.setAttribute("cy", points[j][1]); });
    hand.setAttribute("cx", points[points.length - 1][0]);
    hand.setAttribute("cy", points[points.length - 1][1]);
    readout.textContent = `t = ${data.t[k].toFixed(2)} s · ${data.phase[k]} · θ̂${data.failed} = ` +
      `${data.swing[k].toFixed(3)} rad · brake ${data.failed} ${data.braked[k] ? "on (locked)" : "off (free-swinging)"}`;
  };
  let timer = null;
  const stop = () => { clearInterval(timer); timer = null; play.textContent = "Play"; };
  slider.addEventListener("input", () => show(Number(slider.value)));
  play.addEventListener("click", () => {
    if (timer) return stop();
    if (Number(slider.value) >= data.t.length - 1) slider.value = 0;
    play.textContent = "Pause";
    timer = setInterval(() => {
      const next = Number(slider.value) + 2;
      slider.value = Math.min(next, data.t.length - 1);
      show(Number(slider.value));
      if (next >= data.t.length - 1) stop();
    }, 40);
  });
  figure.querySelector(".controls").hidden = false;
  show(Number(slider.value));
}
