// The field from above (global frame: team 1 attacks to the right), with every robot's true
// pose (filled) and estimate (ring, joined to the truth; magenta while flipped) and the ball.
'use strict';

/** The bits of a robot's flags in a kept frame, as ViewerFlags in Evaluation/ViewerData.h. */
const ViewerFlags = { estimateValid: 1, flipped: 2, penalized: 4, fallen: 8, playing: 16 };

const robotColours = {
  1: ['#145ac8', '#28bee6', '#3c3c8c', '#788cfa', '#00a0b4', '#142878'],
  2: ['#d21e1e', '#fa8c14', '#a03c5a', '#fa7878', '#e6c800', '#821428'],
};
const flippedColour = '#e000e0';

function robotColour(robot) {
  const shades = robotColours[robot.team] || robotColours[1];
  return shades[Math.min(Math.max(robot.number, 1), 6) - 1];
}

/** The index of the last kept frame at or before t (0 before the first). */
function frameAt(times, t) {
  let lo = 0, hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

function lerpAngle(a, b, s) {
  let d = b - a;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return a + s * d;
}

/** A robot's pose at t, between the kept frames around it (no blending across a jump, e.g. a placement). */
function poseAt(match, robot, t) {
  const times = match.time, k = frameAt(times, t), n = times.length;
  const next = Math.min(k + 1, n - 1);
  let s = next > k ? (t - times[k]) / (times[next] - times[k]) : 0;
  s = Math.min(Math.max(s, 0), 1);
  const jump = Math.hypot(robot.x[next] - robot.x[k], robot.y[next] - robot.y[k]) > 0.3 ||
               Math.hypot(robot.estimateX[next] - robot.estimateX[k], robot.estimateY[next] - robot.estimateY[k]) > 0.3;
  if (jump) s = 0;
  const mix = (a) => a[k] + s * (a[next] - a[k]);
  return {
    x: mix(robot.x), y: mix(robot.y), heading: lerpAngle(robot.heading[k], robot.heading[next], s),
    estimateX: mix(robot.estimateX), estimateY: mix(robot.estimateY),
    estimateHeading: lerpAngle(robot.estimateHeading[k], robot.estimateHeading[next], s),
    flags: robot.flags[k],
  };
}

class FieldView {
  constructor(canvas, field) {
    this.canvas = canvas;
    this.field = field;
    this.margin = 0.25; // m around the carpet
    this.drawn = [];    // screen positions of the robots' true poses as last drawn (CSS px)
  }

  /** Canvas size from its width on the page; returns the scale (CSS px / m). */
  layout() {
    const f = this.field, ratio = window.devicePixelRatio || 1;
    const length = f.fieldLength + 2 * f.borderStripWidth + 2 * this.margin;
    const width = f.fieldWidth + 2 * f.borderStripWidth + 2 * this.margin;
    const cssWidth = this.canvas.clientWidth || 600;
    this.scale = cssWidth / length;
    const cssHeight = Math.round(width * this.scale);
    if (this.canvas.width !== Math.round(cssWidth * ratio) || this.canvas.height !== Math.round(cssHeight * ratio)) {
      this.canvas.width = Math.round(cssWidth * ratio);
      this.canvas.height = Math.round(cssHeight * ratio);
      this.canvas.style.height = cssHeight + 'px';
    }
    this.ratio = ratio;
    this.halfLength = length / 2;
    this.halfWidth = width / 2;
  }

  px(x, y) { return [(x + this.halfLength) * this.scale, (this.halfWidth - y) * this.scale]; }

  drawField(ctx) {
    const f = this.field, s = this.scale;
    ctx.fillStyle = '#3c3c3c';
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    const cl = f.fieldLength / 2 + f.borderStripWidth, cw = f.fieldWidth / 2 + f.borderStripWidth;
    const [cx, cy] = this.px(-cl, cw);
    ctx.fillStyle = '#327832';
    ctx.fillRect(cx, cy, 2 * cl * s, 2 * cw * s);
    ctx.strokeStyle = '#ebebeb';
    ctx.lineWidth = Math.max(1, f.lineWidth * s);
    const hl = f.fieldLength / 2 - f.lineWidth / 2, hw = f.fieldWidth / 2 - f.lineWidth / 2;
    const rect = (x0, y0, x1, y1) => {
      const [a, b] = this.px(x0, y0), [c, d] = this.px(x1, y1);
      ctx.strokeRect(a, b, c - a, d - b);
    };
    const line = (x0, y0, x1, y1) => {
      ctx.beginPath();
      ctx.moveTo(...this.px(x0, y0));
      ctx.lineTo(...this.px(x1, y1));
      ctx.stroke();
    };
    rect(-hl, hw, hl, -hw);
    line(0, hw, 0, -hw);
    ctx.beginPath();
    ctx.arc(...this.px(0, 0), f.centreCircleRadius * s, 0, 2 * Math.PI);
    ctx.stroke();
    const goal = f.goalColour === 'yellow' ? '#f0dc00' : '#ebebeb';
    for (const side of [-1, 1]) {
      rect(side * hl, f.penaltyAreaWidth / 2, side * (hl - f.penaltyAreaLength), -f.penaltyAreaWidth / 2);
      if (f.goalAreaLength > 0)
        rect(side * hl, f.goalAreaWidth / 2, side * (hl - f.goalAreaLength), -f.goalAreaWidth / 2);
      const mark = this.px(side * (f.fieldLength / 2 - f.penaltyMarkDistance), 0);
      ctx.fillStyle = '#ebebeb';
      ctx.fillRect(mark[0] - 2, mark[1] - 2, 4, 4);
      const x = side * f.fieldLength / 2, back = side * (f.fieldLength / 2 + f.goalDepth);
      const y = f.goalInnerWidth / 2 + f.goalPostRadius;
      ctx.save();
      ctx.strokeStyle = goal;
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(...this.px(x, y));
      ctx.lineTo(...this.px(back, y));
      ctx.lineTo(...this.px(back, -y));
      ctx.lineTo(...this.px(x, -y));
      ctx.stroke();
      ctx.fillStyle = goal;
      for (const py of [y, -y]) {
        ctx.beginPath();
        ctx.arc(...this.px(x, py), Math.max(2, f.goalPostRadius * s), 0, 2 * Math.PI);
        ctx.fill();
      }
      ctx.restore();
    }
    ctx.fillStyle = '#ddd';
    ctx.font = '12px system-ui, sans-serif';
    ctx.fillText('team 1 attacks \u2192', 8, 14);
  }

  drawTrail(ctx, match, robot, t, colour) {
    const times = match.time, end = frameAt(times, t), start = frameAt(times, t - 10);
    ctx.save();
    ctx.strokeStyle = colour;
    ctx.globalAlpha = 0.45;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    for (let k = start; k <= end; ++k) {
      const [x, y] = this.px(robot.x[k], robot.y[k]);
      const jump = k > start && Math.hypot(robot.x[k] - robot.x[k - 1], robot.y[k] - robot.y[k - 1]) > 0.3;
      if (k === start || jump) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
    ctx.restore();
  }

  drawRobot(ctx, robot, pose, colour, selected) {
    const s = this.scale, r = Math.max(5, 0.15 * s), flags = pose.flags;
    const [x, y] = this.px(pose.x, pose.y);
    const heading = (px, py, angle, length) => {
      ctx.beginPath();
      ctx.moveTo(px, py);
      ctx.lineTo(px + length * Math.cos(angle), py - length * Math.sin(angle));
      ctx.stroke();
    };
    ctx.save();
    if (flags & ViewerFlags.penalized) ctx.globalAlpha = 0.35;
    if (flags & ViewerFlags.estimateValid) {
      const flipped = flags & ViewerFlags.flipped;
      const [ex, ey] = this.px(pose.estimateX, pose.estimateY);
      ctx.strokeStyle = flipped ? flippedColour : colour;
      ctx.lineWidth = flipped ? 2.5 : 1.5;
      ctx.setLineDash([4, 3]);
      ctx.beginPath();
      ctx.moveTo(x, y);
      ctx.lineTo(ex, ey);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.beginPath();
      ctx.arc(ex, ey, r, 0, 2 * Math.PI);
      ctx.stroke();
      heading(ex, ey, pose.estimateHeading, 2 * r);
      if (flipped) {
        ctx.fillStyle = flippedColour;
        ctx.font = 'bold 11px system-ui, sans-serif';
        ctx.fillText('flipped', ex + r + 2, ey - r);
      }
    }
    ctx.fillStyle = colour;
    ctx.strokeStyle = selected ? '#fff' : '#111';
    ctx.lineWidth = selected ? 3 : 1;
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 2;
    heading(x, y, pose.heading, 2 * r);
    ctx.fillStyle = '#fff';
    ctx.font = `bold ${Math.round(r * 1.2)}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(robot.number), x, y + 1);
    if (flags & ViewerFlags.fallen) {
      ctx.fillStyle = '#000';
      ctx.font = `bold ${Math.round(r * 2)}px system-ui, sans-serif`;
      ctx.fillText('\u00d7', x + r, y - r);
    }
    ctx.restore();
    return [x, y];
  }

  /** The match at time t; `selected`: the robot whose camera is shown (or -1). */
  draw(match, t, selected) {
    this.layout();
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    this.drawField(ctx);
    this.drawn = [];
    if (!match || !match.time.length) return;
    match.robots.forEach((robot) => this.drawTrail(ctx, match, robot, t, robotColour(robot)));
    match.robots.forEach((robot, i) => {
      this.drawn.push(this.drawRobot(ctx, robot, poseAt(match, robot, t), robotColour(robot), i === selected));
    });
    const k = frameAt(match.time, t);
    const [bx, by] = this.px(match.ball.x[k], match.ball.y[k]);
    ctx.fillStyle = this.field.ballColour === 'orange' ? '#ff8c00' : '#f4f4f4';
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(bx, by, Math.max(3, this.field.ballRadius * this.scale), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    // What was drawn, for the browser test and for picking a robot.
    this.canvas.dataset.robots = JSON.stringify(this.drawn.map(([x, y]) => [Math.round(x), Math.round(y)]));
  }

  /** The robot drawn nearest to (x, y) (CSS px in the canvas), or -1. */
  robotNear(x, y) {
    let best = -1, distance = 30;
    this.drawn.forEach(([rx, ry], i) => {
      const d = Math.hypot(rx - x, ry - y);
      if (d < distance) { best = i; distance = d; }
    });
    return best;
  }
}
