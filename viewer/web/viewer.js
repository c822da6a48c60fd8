/* ICPGolog replay viewer.
 *
 * Reads the replay embedded in <script id="replay-data"> (written by
 * viewer/icp_replay from an rcg game log and the agents' JSON-lines traces)
 * and draws one frame at a time on a canvas.  Field coordinates are metres
 * with x to the right and y down (rcssserver's), angles degrees clockwise.
 *
 * After each frame is drawn, <pre id="state"> holds the page's state as
 * JSON (cycle, play mode, score, ball and players as drawn, the overlays),
 * so tests and tools can read what is shown without decoding pixels.
 *
 * URL fragment: #cycle=N&hide=A,B&view=field&play=1&speed=2&zoom=3&center=X,Y&keys=K1,K2
 *   cycle  show the first frame of cycle N (or the last one before it)
 *   hide   agents whose overlays start hidden ("all" for every agent)
 *   view   "field": the field alone, for snapshots
 *   play   1: start playing
 *   speed  playback speed factor
 *   zoom   zoom factor (1: the whole field); with it, center=X,Y (metres),
 *          otherwise the view follows the ball
 *   keys   key names dispatched as keydown events after start (tests the shortcuts),
 *          or click:ID (a click on that element), scrub:N (the scrub bar set to frame N);
 *          the cycle after each key is kept in the state as keys_trace
 *   probe  cycles drawn in turn, their states kept in <pre id="probes"> (tests)
 */
(function () {
  'use strict';

  var data = JSON.parse(document.getElementById('replay-data').textContent);
  var frames = data.frames || [];
  var field = data.field;
  var traces = data.traces || {};
  var agentNames = Object.keys(traces).sort(function (a, b) {   // p2 before p10
    return a.localeCompare(b, 'en', { numeric: true });
  });
  var frameOfTime = {};   // cycle -> index of its first frame
  frames.forEach(function (f, i) { if (!(f.t in frameOfTime)) frameOfTime[f.t] = i; });

  var COLOURS = {
    l: '#ffd21f', r: '#3d9bff', lGoalie: '#9be22d', rGoalie: '#c77dff',
    pitch: '#3b8d3b', stripe: '#388738', surround: '#2e6f2e', line: '#f4f4f4',
    ball: '#ffffff', text: '#111111'
  };
  var AGENT_COLOURS = ['#ff7a00', '#00e5ff', '#ff4fd8', '#b6ff3b', '#ff3b3b', '#ffffff', '#ffe08a', '#9fa8ff'];
  var SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];
  var CYCLE_MS = 100;
  var MARGIN = 5;  // metres of surround drawn around the pitch

  var view = {
    keyTrace: null,
    frame: 0, playing: false, speed: 1, timer: null,
    hidden: {}, scale: 1, ox: 0, oy: 0, cssW: 0, cssH: 0,
    zoom: 1, cx: 0, cy: 0, follow: false,  // zoom factor, field point at the centre, follow the ball
    playerTrails: false                    // draw the players' last TRAIL cycles too
  };
  var TRAIL = 10;       // cycles of ball trail drawn behind the ball
  var PATH_KEEP = 10;   // cycles a projected path stays after its last point

  var el = function (id) { return document.getElementById(id); };
  var canvas = el('field');
  var ctx = canvas.getContext('2d');

  // ---------------------------------------------------------------- agents

  var agents = agentNames.map(function (name, i) {
    var events = traces[name];
    return {
      name: name,
      colour: AGENT_COLOURS[i % AGENT_COLOURS.length],
      events: events,
      times: events.map(function (e) { return e.time; }),
      player: agentPlayer(name, events)
    };
  });

  /* The player an agent controls: a "player" field of its events ("l2"),
     else its name: the last number is the uniform number, a leading
     "r"/"right" the right side, otherwise the left side. */
  function agentPlayer(name, events) {
    for (var i = 0; i < events.length; i++) {
      var p = events[i].player;
      if (typeof p === 'string') {
        var m0 = /^([lr])[_-]?(\d+)$/i.exec(p);
        if (m0) return { side: m0[1].toLowerCase(), unum: +m0[2] };
      }
    }
    var m = /(\d+)\D*$/.exec(name);
    if (!m) return null;
    var side = /^(r|right)([^a-z]|$)/i.test(name) ? 'r' : 'l';
    return { side: side, unum: +m[1] };
  }

  // index of the last event with time <= t, -1 if none
  function lastAtOrBefore(times, t) {
    var lo = 0, hi = times.length - 1, ans = -1;
    while (lo <= hi) {
      var mid = (lo + hi) >> 1;
      if (times[mid] <= t) { ans = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return ans;
  }

  function text(v) {
    if (v === undefined || v === null) return '';
    return typeof v === 'string' ? v : JSON.stringify(v);
  }

  /* What an agent's overlay shows at cycle t. */
  function overlayAt(agent, t) {
    var last = lastAtOrBefore(agent.times, t);
    var o = { plan: null, projection: null, sends: [], paths: {}, wait: null,
              exog: null, sense: null, end: null };
    var seenPath = {};
    var sendsFound = 0, lastDone = -1;   // index of the latest send / exog / end
    for (var j = last; j >= 0; j--) {
      var kj = agent.events[j].kind;
      if (kj === 'send' || kj === 'exog' || kj === 'end') { lastDone = j; break; }
    }
    for (var i = last; i >= 0; i--) {
      var e = agent.events[i];
      switch (e.kind) {
        case 'print': if (o.plan === null) o.plan = { time: e.time, text: text(e.text) }; break;
        case 'project': if (o.projection === null) o.projection = e; break;
        case 'send':
          if (sendsFound < 6) {
            o.sends.push({ time: e.time, action: text(e.action), own: e.own !== false,
                           actor: e.actor === undefined || e.actor === null ? null : text(e.actor) });
            sendsFound++;
          }
          break;
        case 'wait': if (o.wait === null && i > lastDone) o.wait = e; break;
        case 'exog': if (o.exog === null) o.exog = e; break;
        case 'sense': if (o.sense === null) o.sense = e; break;
        case 'end': if (o.end === null) o.end = e; break;
        case 'path':
          // the latest path of each object, until PATH_KEEP cycles after its last point
          var key = text(e.object);
          if (!seenPath[key]) {
            seenPath[key] = true;
            var pts = e.points, end = pts.length ? pts[pts.length - 1][0] : e.time;
            if (t <= Math.max(end, e.time) + PATH_KEEP) o.paths[key] = e;
          }
          break;
      }
    }
    // (a wait is shown only while nothing was sent or arrived after it)
    return o;
  }

  // ---------------------------------------------------------------- geometry

  function resize() {
    var box = el('pitch').getBoundingClientRect();
    var w = Math.max(200, Math.floor(box.width)), h = Math.max(140, Math.floor(box.height));
    var dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    var fw = field.length + 2 * MARGIN, fh = field.width + 2 * MARGIN;
    view.scale = Math.min(w / fw, h / fh) * view.zoom;
    view.ox = w / 2;
    view.oy = h / 2;
    if (view.zoom === 1) { view.cx = 0; view.cy = 0; }
    else if (view.follow && frames.length) { view.cx = frames[view.frame].ball[0]; view.cy = frames[view.frame].ball[1]; }
    view.cssW = w; view.cssH = h;
  }

  function px(x) { return view.ox + (x - view.cx) * view.scale; }
  function py(y) { return view.oy + (y - view.cy) * view.scale; }
  function fieldX(cssX) { return view.cx + (cssX - view.ox) / view.scale; }
  function fieldY(cssY) { return view.cy + (cssY - view.oy) / view.scale; }
  function round1(v) { return Math.round(v * 10) / 10; }

  // ---------------------------------------------------------------- drawing

  function drawField() {
    var s = view.scale, L = field.length / 2, W = field.width / 2;
    ctx.fillStyle = COLOURS.surround;
    ctx.fillRect(0, 0, view.cssW, view.cssH);
    // grass stripes
    var n = 10;
    for (var i = 0; i < n; i++) {
      ctx.fillStyle = i % 2 ? COLOURS.stripe : COLOURS.pitch;
      ctx.fillRect(px(-L + i * field.length / n), py(-W), field.length / n * s + 0.5, field.width * s);
    }
    ctx.strokeStyle = COLOURS.line;
    ctx.lineWidth = Math.max(1, 0.12 * s);
    ctx.strokeRect(px(-L), py(-W), field.length * s, field.width * s);
    line(0, -W, 0, W);
    circle(0, 0, field.center_circle_r, false);
    spot(0, 0);
    [-1, 1].forEach(function (side) {
      var gx = side * L;
      // penalty and goal areas
      rect(gx, -field.penalty_area_width / 2, -side * field.penalty_area_length, field.penalty_area_width);
      rect(gx, -field.goal_area_width / 2, -side * field.goal_area_length, field.goal_area_width);
      var spx = gx - side * field.penalty_spot_dist;
      spot(spx, 0);
      // penalty arc: the part of the circle around the spot outside the area
      var dx = field.penalty_area_length - field.penalty_spot_dist;
      var a = Math.acos(Math.min(1, dx / field.center_circle_r));
      ctx.beginPath();
      if (side < 0) ctx.arc(px(spx), py(0), field.center_circle_r * s, -a, a);
      else ctx.arc(px(spx), py(0), field.center_circle_r * s, Math.PI - a, Math.PI + a);
      ctx.stroke();
      // corner arcs
      [-1, 1].forEach(function (vy) {
        ctx.beginPath();
        var start = side < 0 ? (vy < 0 ? 0 : -Math.PI / 2) : (vy < 0 ? Math.PI / 2 : Math.PI);
        ctx.arc(px(gx), py(vy * W), field.corner_arc_r * s, start, start + Math.PI / 2);
        ctx.stroke();
      });
      // goal: net behind the line, posts at the ends
      var gw = field.goal_width / 2, gd = field.goal_depth;
      ctx.fillStyle = 'rgba(255,255,255,0.25)';
      ctx.fillRect(Math.min(px(gx), px(gx + side * gd)), py(-gw), gd * s, field.goal_width * s);
      ctx.strokeRect(Math.min(px(gx), px(gx + side * gd)), py(-gw), gd * s, field.goal_width * s);
      ctx.fillStyle = COLOURS.line;
      [-gw, gw].forEach(function (y) {
        ctx.beginPath();
        ctx.arc(px(gx), py(y), Math.max(2, field.goal_post_r * s), 0, 2 * Math.PI);
        ctx.fill();
      });
    });
  }

  function line(x1, y1, x2, y2) {
    ctx.beginPath(); ctx.moveTo(px(x1), py(y1)); ctx.lineTo(px(x2), py(y2)); ctx.stroke();
  }
  function rect(x, y, w, h) {
    var x1 = px(Math.min(x, x + w)), y1 = py(Math.min(y, y + h));
    ctx.strokeRect(x1, y1, Math.abs(w) * view.scale, Math.abs(h) * view.scale);
  }
  function circle(x, y, r, fill) {
    ctx.beginPath(); ctx.arc(px(x), py(y), r * view.scale, 0, 2 * Math.PI);
    if (fill) ctx.fill(); else ctx.stroke();
  }
  function spot(x, y) {
    ctx.fillStyle = COLOURS.line;
    ctx.beginPath(); ctx.arc(px(x), py(y), Math.max(1.5, 0.2 * view.scale), 0, 2 * Math.PI); ctx.fill();
  }

  function playerRadiusPx(p) {
    var type = data.player_types[p[2]];
    var size = (type && type.player_size) || field.player_size;
    return Math.max(size * view.scale, 8);
  }

  function drawPlayers(fr, shown) {
    fr.players.forEach(function (p) {
      var side = p[0], unum = p[1], state = p[3];
      if (state === 0) return;  // disabled: not on the field
      var x = px(p[4]), y = py(p[5]), r = playerRadiusPx(p);
      var goalie = (state & 0x8) !== 0, kicking = (state & 0x2) !== 0;
      var body = p[8] * Math.PI / 180;
      // the kickable area, at true size, once it is larger than the drawn body
      var type = data.player_types[p[2]];
      var kr = (((type && type.player_size) || field.player_size) +
                ((type && type.kickable_margin) || field.kickable_margin)) * view.scale;
      if (kr > r + 3) {
        ctx.strokeStyle = 'rgba(255,255,255,0.35)';
        ctx.lineWidth = 1;
        ctx.beginPath(); ctx.arc(x, y, kr, 0, 2 * Math.PI); ctx.stroke();
      }
      ctx.fillStyle = COLOURS[side + (goalie ? 'Goalie' : '')];
      ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI); ctx.fill();
      ctx.lineWidth = kicking ? 3 : 1.5;
      ctx.strokeStyle = kicking ? '#ffffff' : '#111111';
      ctx.stroke();
      // body direction: a needle from the centre past the rim
      ctx.strokeStyle = '#111111';
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.moveTo(x + Math.cos(body) * r * 0.55, y + Math.sin(body) * r * 0.55);
      ctx.lineTo(x + Math.cos(body) * r * 1.6, y + Math.sin(body) * r * 1.6);
      ctx.stroke();
      ctx.fillStyle = COLOURS.text;
      ctx.font = 'bold ' + Math.round(r * 1.05) + 'px system-ui, "DejaVu Sans", sans-serif';
      ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
      ctx.fillText(String(unum), x, y + 0.5);
      shown.push({ side: side, unum: unum, x: p[4], y: p[5], body: p[8], neck: p[9],
                   goalie: goalie, px: round1(x), py: round1(y), r: round1(r) });
    });
  }

  function drawTrail() {
    var from = Math.max(0, view.frame - TRAIL);
    if (from >= view.frame) return;
    ctx.save();
    if (view.playerTrails) {
      frames[view.frame].players.forEach(function (p) {
        if (p[3] === 0) return;
        ctx.strokeStyle = p[0] === 'l' ? 'rgba(255,210,31,0.6)' : 'rgba(61,155,255,0.6)';
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        var started = false;
        for (var i = from; i <= view.frame; i++) {
          var q = findPlayer(frames[i], { side: p[0], unum: p[1] });
          if (!q) continue;
          if (!started) { ctx.moveTo(px(q[4]), py(q[5])); started = true; } else ctx.lineTo(px(q[4]), py(q[5]));
        }
        ctx.stroke();
      });
    }
    ctx.strokeStyle = 'rgba(255,255,255,0.55)';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    for (var i = from; i <= view.frame; i++) {
      var b = frames[i].ball;
      if (i === from) ctx.moveTo(px(b[0]), py(b[1])); else ctx.lineTo(px(b[0]), py(b[1]));
    }
    ctx.stroke();
    ctx.restore();
  }

  function drawBall(fr) {
    var b = fr.ball, r = Math.max(field.ball_size * view.scale * 2, 4.5);
    ctx.fillStyle = COLOURS.ball;
    ctx.strokeStyle = '#000000';
    ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.arc(px(b[0]), py(b[1]), r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    return { x: b[0], y: b[1], vx: b[2], vy: b[3], px: round1(px(b[0])), py: round1(py(b[1])), r: round1(r) };
  }

  function findPlayer(fr, who) {
    if (!who) return null;
    for (var i = 0; i < fr.players.length; i++) {
      var p = fr.players[i];
      if (p[0] === who.side && p[1] === who.unum && p[3] !== 0) return p;
    }
    return null;
  }

  /* Where the projected object really was at cycle tc: the ball, or the
     player named by the path (a uniform number, "l3"/"r5", "opp(5)" for
     the other team than the agent's), null if unknown or not yet shown. */
  function actualAt(agent, obj, tc) {
    var i = frameOfTime[tc];
    if (i === undefined || i > view.frame) return null;
    var fr = frames[i];
    if (obj === 'ball') return fr.ball;
    var own = agent.player ? agent.player.side : 'l', other = own === 'l' ? 'r' : 'l', m, who = null;
    if ((m = /^(\d+)$/.exec(obj))) who = { side: own, unum: +m[1] };
    else if ((m = /^([lr])[_-]?(\d+)$/i.exec(obj))) who = { side: m[1].toLowerCase(), unum: +m[2] };
    else if ((m = /^opp\((\d+)\)$/.exec(obj))) who = { side: other, unum: +m[1] };
    var p = findPlayer(fr, who);
    return p ? [p[4], p[5]] : null;
  }

  /* The largest distance (m) between a projected path and what happened,
     over its cycles already shown; null if none can be compared yet. */
  function pathError(agent, obj, path) {
    var worst = null;
    path.points.forEach(function (q) {
      var a = actualAt(agent, obj, q[0]);
      if (!a) return;
      var d = Math.sqrt((a[0] - q[1]) * (a[0] - q[1]) + (a[1] - q[2]) * (a[1] - q[2]));
      if (worst === null || d > worst) worst = d;
    });
    return worst === null ? null : Math.round(worst * 100) / 100;
  }

  // [x, y] pairs written in an action, e.g. kickTo(3,[-18.71,-1.88],0.4)
  function targetsOf(action) {
    var re = /\[\s*(-?\d+(?:\.\d+)?(?:e-?\d+)?)\s*,\s*(-?\d+(?:\.\d+)?(?:e-?\d+)?)\s*\]/gi, m, out = [];
    while ((m = re.exec(action)) !== null) out.push([+m[1], +m[2]]);
    return out;
  }

  function drawOverlay(agent, o, fr, t) {
    var c = agent.colour;
    ctx.save();
    // projected paths (setBallProj / setPlayerProj)
    Object.keys(o.paths).forEach(function (obj) {
      var pts = o.paths[obj].points;
      if (!pts.length) return;
      ctx.strokeStyle = c; ctx.fillStyle = c;
      ctx.lineWidth = 2;
      ctx.setLineDash(obj === 'ball' ? [6, 4] : []);
      ctx.beginPath();
      pts.forEach(function (q, i) { if (i) ctx.lineTo(px(q[1]), py(q[2])); else ctx.moveTo(px(q[1]), py(q[2])); });
      ctx.stroke();
      ctx.setLineDash([]);
      pts.forEach(function (q) {
        ctx.globalAlpha = q[0] < t ? 0.45 : 1;
        ctx.beginPath(); ctx.arc(px(q[1]), py(q[2]), 2.5, 0, 2 * Math.PI); ctx.fill();
        // projected against actual, once that cycle has been shown
        var a = actualAt(agent, obj, q[0]);
        if (a) {
          ctx.lineWidth = 1;
          ctx.beginPath(); ctx.moveTo(px(q[1]), py(q[2])); ctx.lineTo(px(a[0]), py(a[1])); ctx.stroke();
        }
      });
      ctx.globalAlpha = 1;
      var end = pts[pts.length - 1];
      ctx.font = '11px system-ui, "DejaVu Sans", sans-serif';
      ctx.textAlign = 'left'; ctx.textBaseline = 'bottom';
      ctx.fillText(obj + ' @' + end[0], px(end[1]) + 5, py(end[2]) - 3);
    });
    // targets of the last ability sent, joined to the agent's player
    var p = findPlayer(fr, agent.player);
    if (o.sends.length) {
      targetsOf(o.sends[0].action).forEach(function (q) {
        var x = px(q[0]), y = py(q[1]);
        ctx.strokeStyle = c; ctx.lineWidth = 2.5;
        ctx.beginPath(); ctx.moveTo(x - 6, y - 6); ctx.lineTo(x + 6, y + 6);
        ctx.moveTo(x - 6, y + 6); ctx.lineTo(x + 6, y - 6); ctx.stroke();
        if (p) {
          ctx.lineWidth = 1; ctx.setLineDash([2, 4]);
          ctx.beginPath(); ctx.moveTo(px(p[4]), py(p[5])); ctx.lineTo(x, y); ctx.stroke();
          ctx.setLineDash([]);
        }
      });
    }
    // ring and label at the agent's player
    if (p) {
      var x = px(p[4]), y = py(p[5]), r = playerRadiusPx(p);
      ctx.strokeStyle = c; ctx.lineWidth = 2.5;
      ctx.beginPath(); ctx.arc(x, y, r + 4, 0, 2 * Math.PI); ctx.stroke();
      var label = [];
      if (o.projection && typeof o.projection.prob === 'number') label.push('P=' + o.projection.prob.toFixed(2));
      if (o.sends.length) {
        var s0 = o.sends[0];
        label.push(s0.action.replace(/\(.*$/, '') + (s0.own ? '' : s0.actor ? ' (for ' + s0.actor + ')' : ' (not executed)'));
      }
      if (label.length) {
        ctx.font = 'bold 12px system-ui, "DejaVu Sans", sans-serif';
        ctx.textAlign = 'left'; ctx.textBaseline = 'middle';
        var s = label.join('  '), w = ctx.measureText(s).width;
        ctx.fillStyle = 'rgba(0,0,0,0.6)';
        ctx.fillRect(x + r + 7, y - 9, w + 8, 18);
        ctx.fillStyle = c;
        ctx.fillText(s, x + r + 11, y);
      }
    }
    ctx.restore();
  }

  // ---------------------------------------------------------------- timeline

  var tl = el('timeline'), tctx = tl.getContext('2d');
  var MARK_KINDS = { send: 1, project: 0.7, print: 0.7, exog: 0.45, wait: 0.3, end: 1 };

  /* Cycles with an event of a visible agent, sorted, no duplicates. */
  function eventCycles() {
    var seen = {}, out = [];
    agents.forEach(function (a) {
      if (view.hidden[a.name]) return;
      a.events.forEach(function (e) {
        if (MARK_KINDS[e.kind] !== undefined && !seen[e.time]) { seen[e.time] = true; out.push(e.time); }
      });
    });
    return out.sort(function (x, y) { return x - y; });
  }

  function timelineX(t, w) {
    var t0 = frames[0].t, t1 = frames[frames.length - 1].t;
    return t1 > t0 ? 4 + (t - t0) / (t1 - t0) * (w - 8) : w / 2;
  }

  var tlCache = { key: null, canvas: null, marks: 0 };

  /* The marks are drawn once per size and set of visible agents into an
     offscreen canvas; each frame only copies it and draws the cursor. */
  function drawTimeline() {
    if (!agents.length || !frames.length) return 0;
    var box = tl.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
    var w = Math.max(100, Math.floor(box.width)), h = Math.max(8, Math.floor(box.height));
    var key = w + 'x' + h + '@' + dpr + ':' + agents.map(function (a) { return view.hidden[a.name] ? 0 : 1; }).join('');
    if (tlCache.key !== key) {
      var off = document.createElement('canvas');
      off.width = Math.round(w * dpr); off.height = Math.round(h * dpr);
      var octx = off.getContext('2d');
      octx.setTransform(dpr, 0, 0, dpr, 0, 0);
      octx.fillStyle = '#111417'; octx.fillRect(0, 0, w, h);
      var marks = 0, shownAgents = agents.filter(function (a) { return !view.hidden[a.name]; });
      var rowH = h / Math.max(1, shownAgents.length);
      shownAgents.forEach(function (a, row) {
        var bottom = (row + 1) * rowH;          // one row per agent
        octx.strokeStyle = a.colour;
        a.events.forEach(function (e) {
          var f = MARK_KINDS[e.kind];
          if (f === undefined) return;
          var x = Math.round(timelineX(e.time, w)) + 0.5;
          octx.lineWidth = e.kind === 'send' || e.kind === 'end' ? 2 : 1;
          octx.beginPath(); octx.moveTo(x, bottom); octx.lineTo(x, bottom - f * (rowH - 1)); octx.stroke();
          marks++;
        });
      });
      tlCache = { key: key, canvas: off, marks: marks };
    }
    if (tl.width !== tlCache.canvas.width || tl.height !== tlCache.canvas.height) {
      tl.width = tlCache.canvas.width; tl.height = tlCache.canvas.height;
    }
    tctx.setTransform(1, 0, 0, 1, 0, 0);
    tctx.drawImage(tlCache.canvas, 0, 0);
    tctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    // where we are
    var cx = Math.round(timelineX(frames[view.frame].t, w)) + 0.5;
    tctx.strokeStyle = '#ffffff'; tctx.lineWidth = 1;
    tctx.beginPath(); tctx.moveTo(cx, 0); tctx.lineTo(cx, h); tctx.stroke();
    return tlCache.marks;
  }

  function jumpEvent(dir) {
    if (!frames.length) return;
    var t = frames[view.frame].t, cs = eventCycles(), target = null;
    for (var i = 0; i < cs.length; i++) {
      if (dir > 0 && cs[i] > t) { target = cs[i]; break; }
      if (dir < 0 && cs[i] < t) target = cs[i];
    }
    if (target !== null) { pause(); setFrame(frameOfCycle(target)); }
  }

  // ---------------------------------------------------------------- panel

  function buildPanel() {
    var aside = el('agents');
    agents.forEach(function (a, i) {
      var sec = document.createElement('section');
      sec.className = 'agent';
      sec.style.setProperty('--c', a.colour);
      sec.dataset.agent = a.name;
      var h = document.createElement('h3');
      var cb = document.createElement('input');
      cb.type = 'checkbox'; cb.checked = !view.hidden[a.name];
      cb.id = 'toggle-' + i;
      cb.addEventListener('change', function () { setHidden(a.name, !cb.checked); cb.blur(); });
      var lab = document.createElement('label');
      lab.htmlFor = cb.id;
      lab.textContent = a.name + (a.player ? ' (' + a.player.side + a.player.unum + ')' : '');
      var key = document.createElement('span');
      key.className = 'key';
      key.textContent = i < 9 ? 'key ' + (i + 1) : '';
      h.appendChild(cb); h.appendChild(lab); h.appendChild(key);
      sec.appendChild(h);
      var body = document.createElement('div');
      body.className = 'body';
      sec.appendChild(body);
      aside.appendChild(sec);
      a.section = sec; a.checkbox = cb; a.body = body;
    });
  }

  function clip(s, n) { return s.length > n ? s.slice(0, n - 1) + '\u2026' : s; }

  // a panel row; long values are cut (the whole text is the row's tooltip)
  function row(k, v, cls) {
    var d = document.createElement('div');
    d.className = 'row' + (cls ? ' ' + cls : '');
    var ks = document.createElement('span'); ks.className = 'k'; ks.textContent = k + ' ';
    d.appendChild(ks);
    d.appendChild(document.createTextNode(clip(v, 300)));
    if (v.length > 300) d.title = v;
    return d;
  }

  function describeProjection(p) {
    var s = 'P(' + text(p.cond) + ') = ' + (typeof p.prob === 'number' ? p.prob.toFixed(3) : text(p.prob));
    var extra = [];
    if (p.cached) extra.push('cached');
    if (p.configs !== undefined) extra.push('configs ' + text(p.configs));
    if (p.traces !== undefined) extra.push('traces ' + text(p.traces));
    if (p.pruned !== undefined) extra.push('pruned ' + text(p.pruned));
    return s + (extra.length ? ' (' + extra.join(', ') + ')' : '') + ' @' + p.time;
  }

  function updatePanel(a, o, t) {
    a.section.classList.toggle('off', !!view.hidden[a.name]);
    a.checkbox.checked = !view.hidden[a.name];
    var b = a.body;
    while (b.firstChild) b.removeChild(b.firstChild);
    if (o.plan) b.appendChild(row('plan', o.plan.text + ' @' + o.plan.time, 'plan'));
    if (o.projection) {
      b.appendChild(row('projection', describeProjection(o.projection), 'prob'));
      if (o.projection.program !== undefined) b.appendChild(row('projected program', clip(text(o.projection.program), 240)));
    }
    if (o.wait) b.appendChild(row('waiting for', text(o.wait.cond) + ' @' + o.wait.time));
    if (o.exog) b.appendChild(row('exogenous', text(o.exog.action) + ' @' + o.exog.time));
    if (o.sense) b.appendChild(row('sensed', text(o.sense.action) + ' = ' + text(o.sense.value) + ' @' + o.sense.time));
    Object.keys(o.paths).forEach(function (k) {
      var e = o.paths[k], err = pathError(a, k, e), last = e.points[e.points.length - 1];
      var v = k + ' @' + e.time + (last ? ' \u2192 [' + last[1].toFixed(2) + ', ' + last[2].toFixed(2) + '] @' + last[0] : '') +
              (err === null ? '' : ', off by \u2264 ' + err.toFixed(2) + ' m so far');
      b.appendChild(row('projected', v));
    });
    if (o.end) b.appendChild(row('ended', text(o.end.status) + ' @' + o.end.time));
    if (o.sends.length) {
      b.appendChild(row('abilities sent', ''));
      var ol = document.createElement('ol');
      ol.className = 'sends';
      o.sends.forEach(function (s) {
        var li = document.createElement('li');
        if (s.time === t) li.className = 'now';
        var ts = document.createElement('span'); ts.className = 't'; ts.textContent = s.time;
        li.appendChild(ts); li.appendChild(document.createTextNode(clip(s.action, 200)));
        if (!s.own) {
          li.classList.add('other');
          li.title = s.actor ? 'planned for ' + s.actor + ', not executed by this agent'
                             : 'not executed by this agent\'s body';
          li.appendChild(document.createTextNode(s.actor ? '  (for ' + s.actor + ')' : '  (not executed here)'));
        }
        ol.appendChild(li);
      });
      b.appendChild(ol);
    }
    if (!b.firstChild) b.appendChild(row('', 'nothing yet'));
  }

  // ---------------------------------------------------------------- render

  function render() {
    var started = performance.now();
    renderFrame();
    view.renderMs = performance.now() - started;
  }

  function renderFrame() {
    resize();
    var n = frames.length;
    if (!n) {
      drawField();
      writeState({ cycle: null, frame: 0, frames: 0, playmode: '', score: [0, 0], teams: ['', ''],
                   ball: null, players: [], overlays: {} });
      return;
    }
    var fr = frames[view.frame], t = fr.t;
    drawField();
    var overlays = {};
    agents.forEach(function (a) {
      var o = overlayAt(a, t);
      var visible = !view.hidden[a.name];
      if (visible) drawOverlay(a, o, fr, t);
      updatePanel(a, o, t);
      overlays[a.name] = {
        visible: visible, colour: a.colour,
        player: a.player ? a.player.side + a.player.unum : null,
        plan: o.plan ? o.plan.text : null,
        projection: o.projection ? { cond: text(o.projection.cond), prob: o.projection.prob, time: o.projection.time,
                                     cached: !!o.projection.cached,
                                     program: o.projection.program === undefined ? null : text(o.projection.program) } : null,
        sends: o.sends.map(function (s) { return { time: s.time, action: s.action, own: s.own, actor: s.actor }; }),
        paths: Object.keys(o.paths).map(function (k) {
          var e = o.paths[k];
          return { object: k, made: e.time, points: e.points.length, error: pathError(a, k, e) };
        }),
        waiting: o.wait ? text(o.wait.cond) : null,
        end: o.end ? text(o.end.status) : null
      };
    });
    drawTrail();
    var marks = drawTimeline();
    var shown = [];
    drawPlayers(fr, shown);
    var ball = drawBall(fr);
    // header and controls
    el('team-l').textContent = fr.teams[0] || 'left';
    el('team-r').textContent = fr.teams[1] || 'right';
    el('score-l').textContent = fr.score[0];
    el('score-r').textContent = fr.score[1];
    el('cycle').textContent = t;
    var pm = el('playmode');
    pm.textContent = fr.pm;
    pm.className = fr.pm;
    el('scrub').max = n - 1;
    el('scrub').value = view.frame;
    el('frame-info').textContent = 'frame ' + (view.frame + 1) + ' / ' + n;
    el('btn-play').innerHTML = view.playing ? '||' : '&#x25B6;';
    el('speed').value = String(view.speed);
    writeState({
      cycle: t, frame: view.frame, frames: n,
      first_cycle: frames[0].t, last_cycle: frames[n - 1].t,
      playmode: fr.pm, score: fr.score, teams: fr.teams,
      playing: view.playing, speed: view.speed,
      scale: Math.round(view.scale * 10000) / 10000,
      view: { zoom: view.zoom, center: [Math.round(view.cx * 1000) / 1000, Math.round(view.cy * 1000) / 1000],
              follow: view.follow, player_trails: view.playerTrails },
      canvas: { w: view.cssW, h: view.cssH },
      ball: ball, players: shown, overlays: overlays, timeline_marks: marks
    });
  }

  function writeState(s) {
    if (view.keyTrace) s.keys_trace = view.keyTrace;
    if (view.renderMs !== undefined) s.last_render_ms = Math.round(view.renderMs * 10) / 10;
    if (view.playStart) {   // the last start of playing: its frame and the time since (ms)
      s.play_started = { frame: view.playStart.frame, ms_ago: Math.round(performance.now() - view.playStart.ms) };
    }
    el('state').textContent = JSON.stringify(s);
  }

  /* #probe=C1,C2,...: draw each of these cycles in turn (as a step to it
     would) and keep every state in <pre id="probes">, then go back to the
     cycle shown before; lets a test check several cycles in one page load. */
  function probe(cycles) {
    var keep = view.frame, out = [];
    cycles.forEach(function (c) {
      if (c === '' || isNaN(+c) || !frames.length) return;
      view.frame = frameOfCycle(+c);
      render();
      var st = JSON.parse(el('state').textContent);
      st.probe = +c;
      out.push(st);
    });
    view.frame = keep;
    render();
    el('probes').textContent = JSON.stringify(out);
  }

  // ---------------------------------------------------------------- control

  function setFrame(i) {
    var n = frames.length;
    view.frame = Math.max(0, Math.min(n - 1, i | 0));
    render();
  }

  function frameOfCycle(c) {
    var best = 0;
    for (var i = 0; i < frames.length; i++) {
      if (frames[i].t === c) return i;
      if (frames[i].t < c) best = i;
    }
    return best;
  }

  function step(d) { pause(); setFrame(view.frame + d); }

  /* Playing follows the clock: the frame shown is the one due
     (cycles since the start x 100 ms / speed), so slow drawing skips
     frames instead of slowing the game down. */
  function tick() {
    if (!view.playing) return;
    var ms = CYCLE_MS / view.speed, elapsed = performance.now() - view.playStart.ms;
    var due = view.playStart.frame + Math.floor(elapsed / ms);
    view.frame = Math.min(frames.length - 1, Math.max(view.frame, due));
    if (view.frame >= frames.length - 1) pause();   // stop at the last cycle
    else schedule();
    render();
  }
  function schedule() {
    var ms = CYCLE_MS / view.speed;
    var next = view.playStart.ms + (view.frame - view.playStart.frame + 1) * ms;
    view.timer = setTimeout(tick, Math.max(1, next - performance.now()));
  }
  function play() {
    if (view.playing || frames.length < 2) return;
    if (view.frame >= frames.length - 1) view.frame = 0;
    view.playing = true;
    view.playStart = { ms: performance.now(), frame: view.frame };
    render();
    schedule();
  }
  function pause() {
    view.playing = false;
    if (view.timer) { clearTimeout(view.timer); view.timer = null; }
  }
  function toggle() { if (view.playing) { pause(); render(); } else play(); }

  function setSpeed(v) {
    view.speed = v;
    if (view.playing) {   // go on from here at the new speed
      if (view.timer) clearTimeout(view.timer);
      view.playStart = { ms: performance.now(), frame: view.frame };
      schedule();
    }
    render();
  }
  function changeSpeed(d) {
    var i = SPEEDS.indexOf(view.speed);
    if (i < 0) i = 2;
    setSpeed(SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, i + d))]);
  }

  function setHidden(name, hidden) {
    if (hidden) view.hidden[name] = true; else delete view.hidden[name];
    render();
  }
  function toggleAll() {
    var anyVisible = agents.some(function (a) { return !view.hidden[a.name]; });
    agents.forEach(function (a) { if (anyVisible) view.hidden[a.name] = true; else delete view.hidden[a.name]; });
    render();
  }

  function setZoom(z, atX, atY) {
    var old = view.zoom;
    z = Math.max(1, Math.min(12, z));
    if (atX !== undefined && z !== old) {
      // keep the field point under (atX, atY) where it is
      var fx = fieldX(atX), fy = fieldY(atY);
      view.cx = fx - (fx - view.cx) * old / z;
      view.cy = fy - (fy - view.cy) * old / z;
    }
    view.zoom = z;
    render();
  }
  function toggleFollow() {
    view.follow = !view.follow;
    if (view.follow && view.zoom === 1) view.zoom = 3;
    render();
  }

  function toggleHelp(show) {
    var h = el('help');
    h.hidden = show === undefined ? !h.hidden : !show;
  }

  function onKey(e) {
    if (e.target && e.target.tagName === 'SELECT') return;
    var k = e.key, handled = true;
    if (k === ' ' || k === 'k') toggle();
    else if (k === 'ArrowRight' || k === 'l') step(e.shiftKey ? 10 : 1);
    else if (k === 'ArrowLeft' || k === 'j') step(e.shiftKey ? -10 : -1);
    else if (k === 'PageDown') step(100);
    else if (k === 'PageUp') step(-100);
    else if (k === 'Home') step(-frames.length);
    else if (k === 'End') step(frames.length);
    else if (k === '+' || k === '=') changeSpeed(1);
    else if (k === '-' || k === '_') changeSpeed(-1);
    else if (k === 'o') toggleAll();
    else if (k === 'n') jumpEvent(1);
    else if (k === 'p') jumpEvent(-1);
    else if (k === 'z') setZoom(view.zoom * 1.5);
    else if (k === 'Z' || k === 'x') setZoom(view.zoom / 1.5);
    else if (k === '0') { view.follow = false; setZoom(1); }
    else if (k === 'f') toggleFollow();
    else if (k === 't') { view.playerTrails = !view.playerTrails; render(); }
    else if (k === '?') toggleHelp();
    else if (k === 'Escape') toggleHelp(false);
    else if (/^[1-9]$/.test(k) && agents[+k - 1]) {
      var a = agents[+k - 1];
      setHidden(a.name, !view.hidden[a.name]);
    } else handled = false;
    if (handled) e.preventDefault();
  }

  function parseHash() {
    var out = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      if (!kv) return;
      var i = kv.indexOf('=');
      var k = i < 0 ? kv : kv.slice(0, i), v = i < 0 ? '' : decodeURIComponent(kv.slice(i + 1));
      out[k] = v;
    });
    return out;
  }

  function applyHash() {
    var h = parseHash();
    if (h.hide !== undefined) {
      view.hidden = {};
      var names = h.hide === 'all' ? agentNames : h.hide.split(',');
      names.forEach(function (n) { if (n) view.hidden[n] = true; });
    }
    document.body.classList.toggle('field-only', h.view === 'field');
    if (h.speed && !isNaN(+h.speed) && +h.speed > 0) view.speed = +h.speed;
    if (h.zoom && !isNaN(+h.zoom)) view.zoom = Math.max(1, Math.min(12, +h.zoom));
    if (h.center) {
      var c = h.center.split(',');
      if (c.length === 2 && !isNaN(+c[0]) && !isNaN(+c[1])) { view.cx = +c[0]; view.cy = +c[1]; view.follow = false; }
    } else if (h.zoom && view.zoom > 1) view.follow = true;
    if (h.follow !== undefined) view.follow = h.follow === '1';
    if (h.trails !== undefined) view.playerTrails = h.trails === '1';
    if (h.cycle !== undefined && h.cycle !== '' && !isNaN(+h.cycle)) {
      pause();
      view.frame = frameOfCycle(+h.cycle);
    }
    render();
    if (h.keys) {
      view.keyTrace = [];
      h.keys.split(',').forEach(function (key) {
        var m;
        if ((m = /^click:(.+)$/.exec(key))) {              // a click on the element with that id
          if (el(m[1])) el(m[1]).click();
        } else if ((m = /^scrub:(\d+)$/.exec(key))) {     // the scrub bar dragged to frame N
          el('scrub').value = m[1];
          el('scrub').dispatchEvent(new Event('input', { bubbles: true }));
        } else {
          var shift = /^Shift\+/.test(key);
          key = key.replace(/^Shift\+/, '');
          if (key === 'Space') key = ' ';
          document.dispatchEvent(new KeyboardEvent('keydown', { key: key, shiftKey: shift, bubbles: true }));
        }
        view.keyTrace.push(frames.length ? frames[view.frame].t : null);
      });
      render();
    }
    if (h.probe) probe(h.probe.split(','));
    if (h.play === '1') play();
  }

  // ---------------------------------------------------------------- start

  buildPanel();
  if (!agents.length) el('timeline-box').style.display = 'none';
  el('btn-first').addEventListener('click', function () { step(-frames.length); });
  el('btn-back').addEventListener('click', function () { step(-1); });
  el('btn-play').addEventListener('click', toggle);
  el('btn-fwd').addEventListener('click', function () { step(1); });
  el('btn-last').addEventListener('click', function () { step(frames.length); });
  el('btn-help').addEventListener('click', function () { toggleHelp(); });
  el('speed').addEventListener('change', function () { setSpeed(+el('speed').value); el('speed').blur(); });
  el('scrub').addEventListener('input', function () { pause(); setFrame(+el('scrub').value); });
  // buttons give the focus back, so that space and the arrows stay shortcuts
  Array.prototype.forEach.call(document.querySelectorAll('#controls button'), function (b) {
    b.addEventListener('click', function () { b.blur(); });
  });
  document.addEventListener('keydown', onKey);
  // wheel zooms at the pointer, dragging pans, double click resets
  canvas.addEventListener('wheel', function (e) {
    e.preventDefault();
    var r = canvas.getBoundingClientRect();
    view.follow = false;
    setZoom(view.zoom * (e.deltaY < 0 ? 1.25 : 0.8), e.clientX - r.left, e.clientY - r.top);
  }, { passive: false });
  var drag = null;
  canvas.addEventListener('mousedown', function (e) { drag = { x: e.clientX, y: e.clientY }; });
  window.addEventListener('mouseup', function () { drag = null; });
  window.addEventListener('mousemove', function (e) {
    if (!drag || view.zoom === 1) return;
    view.follow = false;
    view.cx -= (e.clientX - drag.x) / view.scale;
    view.cy -= (e.clientY - drag.y) / view.scale;
    drag = { x: e.clientX, y: e.clientY };
    render();
  });
  tl.addEventListener('click', function (e) {
    if (!frames.length) return;
    var r = tl.getBoundingClientRect(), w = r.width;
    var t0 = frames[0].t, t1 = frames[frames.length - 1].t;
    var t = Math.round(t0 + (e.clientX - r.left - 4) / Math.max(1, w - 8) * (t1 - t0));
    pause();
    setFrame(frameOfCycle(t));
  });
  canvas.addEventListener('dblclick', function () { view.follow = false; setZoom(1); });
  window.addEventListener('resize', render);
  window.addEventListener('hashchange', applyHash);
  applyHash();
})();
