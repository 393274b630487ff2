// fetchworld's viewer: a WebSocket client of simserver (the same Envelopes as
// a TCP client, in protobuf's JSON mapping) that draws the observer's view
// with three.js, shows the minds that agents and the teacher publish, and is
// the teacher's console when the server's token is given (?token=... or the
// field). Every action goes through the teacher role's checks on the server.
'use strict';

const params = new URLSearchParams(location.search);
const PROTOCOL_MAJOR = 1;
const PROTOCOL_MINOR = 4;

// --- The scene ---------------------------------------------------------------
const view = document.getElementById('view');
// Antialiasing unless the WebGL is software (SwiftShader, llvmpipe): there it
// would cost more than half the frame rate (scripts/bench-viewer).
function softwareWebGL() {
  const gl = document.createElement('canvas').getContext('webgl');
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  return /swiftshader|llvmpipe|software/i.test(name);
}
const renderer = new THREE.WebGLRenderer({antialias: params.get('aa') === '1' || !softwareWebGL()});
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x2b2e33);
const camera = new THREE.PerspectiveCamera(50, 1, 0.05, 500);
camera.up.set(0, 0, 1);  // the world is z up
camera.position.set(-6, -7, 7);
const controls = new THREE.OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, 0);
controls.update();
scene.add(new THREE.AmbientLight(0xffffff, 0.55));
const sun = new THREE.DirectionalLight(0xffffff, 0.7);
sun.position.set(4, -3, 10);
scene.add(sun);

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

const vec = (v) => new THREE.Vector3((v && v.x) || 0, (v && v.y) || 0, (v && v.z) || 0);
const colourOf = (c) => new THREE.Color((c && c.r) || 0, (c && c.g) || 0, (c && c.b) || 0);

let room = null;
function buildRoom(size) {
  if (room) scene.remove(room);
  room = new THREE.Group();
  const sx = size.x || 10, sy = size.y || 10, h = size.z || 1;
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(sx, sy),
                               new THREE.MeshLambertMaterial({color: 0x8a8f7a}));
  room.add(floor);
  const grid = new THREE.GridHelper(Math.max(sx, sy), Math.round(Math.max(sx, sy)), 0x666666, 0x777777);
  grid.rotation.x = Math.PI / 2;
  grid.position.z = 0.002;
  room.add(grid);
  const wallMaterial = new THREE.MeshLambertMaterial({color: 0xd9d9cc, transparent: true, opacity: 0.55});
  const t = 0.2;
  for (const [w, d, x, y] of [[sx + 2 * t, t, 0, sy / 2 + t / 2], [sx + 2 * t, t, 0, -sy / 2 - t / 2],
                              [t, sy, sx / 2 + t / 2, 0], [t, sy, -sx / 2 - t / 2, 0]]) {
    const wall = new THREE.Mesh(new THREE.BoxGeometry(w, d, h), wallMaterial);
    wall.position.set(x, y, h / 2);
    room.add(wall);
  }
  scene.add(room);
  camera.position.set(-0.6 * sx, -0.75 * sy, 0.7 * Math.max(sx, sy));
  controls.target.set(0, 0, 0);
  controls.update();
}

function shapeMesh(shape, size, colour) {
  const s = vec(size);
  let geometry;
  if (shape === 'sphere') {
    geometry = new THREE.SphereGeometry(Math.max(s.x, 0.01) / 2, 20, 12);
  } else if (shape === 'cylinder') {
    geometry = new THREE.CylinderGeometry(s.x / 2, s.x / 2, s.z, 20);
    geometry.rotateX(Math.PI / 2);  // three's cylinders stand along y; ours along z
  } else {
    geometry = new THREE.BoxGeometry(s.x || 0.1, s.y || 0.1, s.z || 0.1);
  }
  return new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({color: colourOf(colour)}));
}

const objects = new Map();  // name -> {mesh, trail, points}
const avatars = new Map();  // name -> group
// The agent in a colour no object of the shipped worlds has (the crate is
// orange, the ball red, the block green), the teacher in blue.
const ROLE_COLOURS = {ROLE_AGENT: 0xd23cd2, ROLE_TEACHER: 0x4a78d0, ROLE_OBSERVER: 0x888888};
const showLabels = params.get('labels') !== '0';

// A name that always faces the camera, above what it names.
function labelSprite(text, height) {
  const canvas = document.createElement('canvas');
  const context = canvas.getContext('2d');
  context.font = '28px sans-serif';
  canvas.width = Math.ceil(context.measureText(text).width) + 12;
  canvas.height = 36;
  context.font = '28px sans-serif';
  context.fillStyle = 'rgba(0, 0, 0, 0.55)';
  context.fillRect(0, 0, canvas.width, canvas.height);
  context.fillStyle = '#ffffff';
  context.fillText(text, 6, 28);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial(
      {map: new THREE.CanvasTexture(canvas), depthTest: false}));
  sprite.scale.set(0.3 * canvas.width / canvas.height, 0.3, 1);
  sprite.position.set(0, 0, height + 0.25);
  sprite.userData.label = text;
  sprite.visible = showLabels;
  return sprite;
}

function trailFor(entry) {
  if (!entry.trail) {
    entry.points = [];
    entry.trail = new THREE.Line(new THREE.BufferGeometry(),
                                 new THREE.LineBasicMaterial({color: 0xffee88}));
    scene.add(entry.trail);
  }
  return entry;
}

function updateObjects(seen) {
  const present = new Set();
  for (const o of seen || []) {
    present.add(o.id);
    let entry = objects.get(o.id);
    if (!entry) {
      entry = {mesh: shapeMesh(o.shape, o.size, o.colour)};
      entry.label = labelSprite(o.id, vec(o.size).z / 2);
      entry.mesh.add(entry.label);
      scene.add(entry.mesh);
      objects.set(o.id, entry);
      refreshObjectChoices();
    }
    const p = vec(o.position);
    entry.mesh.position.copy(p);
    entry.mesh.rotation.z = o.yaw || 0;
    // What is held glows: who carries what is seen at a glance.
    entry.mesh.material.emissive.setHex(o.held ? 0x666633 : 0x000000);
    entry.position = p;
    // The flight of a thrown object: a trail while it moves fast and free.
    const speed = vec(o.velocity).length();
    if (!o.held && speed > 1.0) {
      trailFor(entry);
      entry.points.push(p.clone());
      if (entry.points.length > 300) entry.points.shift();
      entry.trail.geometry.setFromPoints(entry.points);
    }
  }
  for (const [name, entry] of objects) {
    if (present.has(name)) continue;
    scene.remove(entry.mesh);
    if (entry.trail) scene.remove(entry.trail);
    objects.delete(name);
  }
}

function clearTrails() {
  for (const entry of objects.values()) {
    if (entry.trail) scene.remove(entry.trail);
    entry.trail = null;
  }
}

function updateAvatars(seen) {
  for (const a of seen || []) {
    const name = a.name || a.id;
    let group = avatars.get(name);
    if (!group) {
      group = new THREE.Group();
      const s = vec(a.size);
      const body = new THREE.Mesh(new THREE.BoxGeometry(s.x || 0.6, s.y || 0.4, s.z || 0.5),
                                  new THREE.MeshLambertMaterial({color: ROLE_COLOURS[a.role] || 0xaaaaaa}));
      group.add(body);
      // A nose where it faces (+x of its body).
      const nose = new THREE.Mesh(new THREE.ConeGeometry(0.08, 0.25, 12),
                                  new THREE.MeshLambertMaterial({color: 0x222222}));
      nose.rotation.z = -Math.PI / 2;
      nose.position.set((s.x || 0.6) / 2 + 0.1, 0, (s.z || 0.5) * 0.25);
      group.add(nose);
      const role = (a.role || '').replace('ROLE_', '').toLowerCase();
      group.add(labelSprite(`${name} (${role})`, (s.z || 0.5) / 2));
      group.userData = {role: a.role};
      scene.add(group);
      avatars.set(name, group);
    }
    group.position.copy(vec(a.position));
    group.rotation.z = a.yaw || 0;
  }
}

// --- Follow camera -----------------------------------------------------------
const follow = document.getElementById('follow');
follow.checked = params.get('follow') === '1';
follow.addEventListener('change', () => changed());
function updateFollow() {
  let agent = null;
  for (const group of avatars.values()) if (group.userData.role === 'ROLE_AGENT') { agent = group; break; }
  if (!agent) return;
  const p = agent.position.clone();
  if (follow.checked) {
    // Behind the agent and above it, turning as it turns, looking where it looks.
    const yaw = agent.rotation.z;
    const behind = new THREE.Vector3(-Math.cos(yaw) * 3, -Math.sin(yaw) * 3, 1.8);
    camera.position.copy(p.clone().add(behind));
    controls.target.copy(p.clone().add(new THREE.Vector3(Math.cos(yaw), Math.sin(yaw), 0)));
    controls.update();
  }
}

// --- Counters, flash, minds --------------------------------------------------
const $ = (id) => document.getElementById(id);
let episodes = 0, rewardCount = 0, percepts = 0;
function flash(value) {
  const f = $('flash');
  f.className = value >= 0 ? 'reward' : 'punish';
  requestAnimationFrame(() => requestAnimationFrame(() => { f.className = ''; }));
}

function onEvent(e) {
  if (e.kind === 'REWARDED') {
    rewardCount += 1;
    showCounts();
    $('last-reward').textContent = `${(e.value || 0).toFixed(2)} by ${e.actor || '?'} at ${(e.time || 0).toFixed(1)} s`;
    flash(e.value || 0);
  } else if (e.kind === 'EPISODE_RESET') {
    // (The reset after the last episode begins none.)
    if (!(e.text || '').includes('teaching ended')) episodes += 1;
    showCounts();
    clearTrails();
  } else if (e.kind === 'THROWN') {
    const entry = objects.get(e.object);
    if (entry) { clearTrails(); trailFor(entry); }
  }
}

function setList(id, items, running) {
  const list = $(id);
  list.textContent = '';
  (items || []).forEach((text, i) => {
    const li = document.createElement('li');
    li.textContent = text;
    if (i === running) li.className = 'running';
    list.appendChild(li);
  });
}

const minds = new Map();  // avatar -> the last Mind it published
// The teacher's own counts, when it publishes them (teacher-bot does): what
// the page saw since it joined would be wrong for a late joiner, and after a seek.
// It publishes after each episode: rewards seen since then are added.
let teacherCounts = null, rewardsAtCounts = 0;
function showCounts() {
  const c = teacherCounts;
  $('episode').textContent = c && c.episode !== undefined ? c.episode : episodes;
  $('rewards').textContent =
      c && c.rewards !== undefined ? c.rewards + rewardCount - rewardsAtCounts : rewardCount;
}

function showMinds() {
  let progress = '';
  for (const [avatar, mind] of minds) {
    if (mind.role === 'ROLE_TEACHER') {
      progress = mind.summary || '';
      continue;
    }
    $('mind-agent').textContent = `${avatar}: ${mind.summary || ''}`;
    $('mind-agent').className = '';
    setList('plan', mind.plan, mind.runningStep === undefined ? 0 : mind.runningStep);
    $('rests-on').textContent = mind.restsOn || '';
    showProof(mind.proof);
    setList('beliefs', mind.beliefs);
    setList('attending', mind.attending);
  }
  $('teacher-counters').textContent = progress;
  showCounts();
}
// The trajectory as a tree that folds: each line that has premises (the
// lines indented under it) opens and closes them; the indentation is kept.
function showProof(text) {
  const box = $('proof');
  if (box.dataset.text === (text || '')) return;  // unchanged: keep what the reader folded
  box.dataset.text = text || '';
  box.textContent = '';
  if (!text) {
    box.textContent = '(no proof)';
    return;
  }
  const lines = text.split('\n').filter((l) => l.trim() !== '');
  const depth = (l) => l.length - l.trimStart().length;
  const stack = [{el: box, depth: -1}];
  lines.forEach((line, i) => {
    while (stack.length > 1 && stack[stack.length - 1].depth >= depth(line)) stack.pop();
    const parent = stack[stack.length - 1].el;
    const hasPremises = i + 1 < lines.length && depth(lines[i + 1]) > depth(line);
    if (hasPremises) {
      const node = document.createElement('details');
      node.open = true;
      const head = document.createElement('summary');
      head.textContent = line;
      node.appendChild(head);
      parent.appendChild(node);
      stack.push({el: node, depth: depth(line)});
    } else {
      const leaf = document.createElement('div');
      leaf.textContent = line;
      parent.appendChild(leaf);
    }
  });
}

$('show-proof').addEventListener('click', () => {
  $('proof').hidden = !$('proof').hidden;
  $('show-proof').textContent = $('proof').hidden ? 'show the proof tree' : 'hide the proof tree';
});

// --- The connection ------------------------------------------------------------
let ws = null, welcome = null, role = null, nextRequest = 1;
const pending = new Map();  // request id -> what was asked
function log(text) {
  const line = document.createElement('div');
  line.textContent = text;
  const box = $('console-log');
  box.prepend(line);
  while (box.childNodes.length > 50) box.removeChild(box.lastChild);
}

function send(body, requestId) {
  if (!ws || ws.readyState !== WebSocket.OPEN) return;
  ws.send(JSON.stringify(Object.assign({protocolMajor: PROTOCOL_MAJOR, requestId: String(requestId || 0)}, body)));
}

function command(action, what) {
  const id = nextRequest++;
  pending.set(String(id), what);
  send({command: action}, id);
}

const socketUrl = () => `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
const helloOf = (token) => ({hello: {protocolMajor: PROTOCOL_MAJOR, protocolMinor: PROTOCOL_MINOR,
                                     role: token ? 'ROLE_TEACHER' : 'ROLE_OBSERVER',
                                     name: token ? 'browser teacher' : 'browser',
                                     options: {token: token || ''}}});
let waitingToTeach = null;  // the token to try again while another holds the teacher's place

// As an observer, or as the teacher with `token`; `watching`: an observer
// that waits for the teacher's place to free (another teacher holds it).
function connect(token, watching = false) {
  if (ws) { ws.onclose = null; ws.close(); }
  welcome = null;
  const asTeacher = Boolean(token) && !watching;
  ws = new WebSocket(socketUrl());
  ws.onopen = () => {
    role = asTeacher ? 'ROLE_TEACHER' : 'ROLE_OBSERVER';
    ws.send(JSON.stringify(helloOf(asTeacher ? token : '')));
    $('status').textContent = 'connected, waiting for the Welcome';
  };
  ws.onmessage = (message) => handle(JSON.parse(message.data));
  ws.onclose = () => {
    $('status').textContent = 'disconnected; retrying';
    setTimeout(() => connect(token, watching), 1000);
  };
}

// While another client is the teacher, the page watches, and asks again
// every few seconds on a second socket; the first Welcome makes it the teacher.
function askToTeach() {
  if (!waitingToTeach) return;
  const token = waitingToTeach;
  const probe = new WebSocket(socketUrl());
  probe.onopen = () => probe.send(JSON.stringify(helloOf(token)));
  probe.onmessage = (message) => {
    const envelope = JSON.parse(message.data);
    if (envelope.welcome) {
      waitingToTeach = null;
      if (ws) { ws.onclose = null; ws.close(); }
      ws = probe;
      role = 'ROLE_TEACHER';
      ws.onmessage = (m) => handle(JSON.parse(m.data));
      ws.onclose = () => {
        $('status').textContent = 'disconnected; retrying';
        setTimeout(() => connect(token), 1000);
      };
      handle(envelope);
    } else if (envelope.error) {
      probe.onclose = null;
      probe.close();
      if (envelope.error.code === 'ERROR_NO_SLOT') setTimeout(askToTeach, 3000);
      else handle(envelope);
    }
  };
  probe.onclose = () => setTimeout(askToTeach, 3000);
}

// A reloaded page's new socket should not find the old one still holding the avatar.
window.addEventListener('pagehide', () => { if (ws) { ws.onclose = null; ws.close(); } });

function handle(envelope) {
  if (envelope.welcome) {
    welcome = envelope.welcome;
    const world = welcome.world || {};
    $('world').textContent = world.name || '?';
    buildRoom(world.roomSize || {});
    changed();
    $('status').textContent = `${role === 'ROLE_TEACHER' ? 'teacher' : 'observer'} of '${world.name}'` +
                              (welcome.lockstep ? ' (lockstep)' : '') +
                              (waitingToTeach ? ': another client is the teacher; watching, and ' +
                                                'asking again every 3 s' : '');
    $('console-actions').hidden = role !== 'ROLE_TEACHER';
    $('console-login').hidden = role === 'ROLE_TEACHER' || Boolean(welcome.replay) ||
                                Boolean(waitingToTeach);
    $('replay-controls').hidden = !welcome.replay;
    if (welcome.replay) {
      $('replay-seek').min = welcome.replayStart || 0;
      $('replay-seek').max = welcome.replayEnd || 0;
      $('status').textContent = `replay of '${world.name}'`;
    }
  } else if (envelope.percept) {
    const p = envelope.percept;
    percepts += 1;
    changed();
    $('time').textContent = (p.time || 0).toFixed(1);
    if (welcome && welcome.replay && !seeking) $('replay-seek').value = p.time || 0;
    $('frame').textContent = p.frame || 0;
    updateObjects(p.objects);
    updateAvatars(p.avatars);
    for (const e of p.events || []) onEvent(e);
    for (const m of p.minds || []) {
      minds.set(m.avatar, m);
      if (m.role === 'ROLE_TEACHER') {
        teacherCounts = m.summary === 'disconnected' ? null : (m.counters || null);
        rewardsAtCounts = rewardCount;
      }
    }
    if ((p.minds || []).length) showMinds();
    // In lockstep the world waits for the teacher's turn: the console answers each frame.
    if (welcome && welcome.lockstep && role === 'ROLE_TEACHER') send({command: {wait: {}}}, 0);
  } else if (envelope.reply) {
    const what = pending.get(envelope.requestId);
    pending.delete(envelope.requestId);
    if (what) log(envelope.reply.accepted ? `${what}: accepted` : `${what}: refused, ${envelope.reply.reason}`);
  } else if (envelope.error) {
    log(`error ${envelope.error.code}: ${envelope.error.message}`);
    $('status').textContent = `error: ${envelope.error.message}`;
    if (envelope.error.code === 'ERROR_UNAUTHORIZED') { ws.onclose = null; }
    if (envelope.error.code === 'ERROR_NO_SLOT' && role === 'ROLE_TEACHER') {
      // Another client is the teacher (teacher-bot, another page): watch, and say so.
      const token = waitingToTeach = $('token').value || params.get('token') || '';
      connect(token, true);
      setTimeout(askToTeach, 3000);
    }
  }
}

// --- The teacher's console -----------------------------------------------------
function refreshObjectChoices() {
  const select = $('object');
  const chosen = select.value;
  select.textContent = '';
  for (const name of objects.keys()) {
    const option = document.createElement('option');
    option.value = option.textContent = name;
    select.appendChild(option);
  }
  if (chosen) select.value = chosen;
}

function teacher() {
  for (const group of avatars.values()) if (group.userData.role === 'ROLE_TEACHER') return group;
  return null;
}
function firstAgent() {
  for (const [name, group] of avatars) if (group.userData.role === 'ROLE_AGENT') return name;
  return '';
}

$('be-teacher').addEventListener('click', () => connect($('token').value));
$('throw').addEventListener('click', () => {
  const t = teacher();
  const yaw = t ? t.rotation.z : 0;
  const direction = {x: Math.cos(yaw) * Math.SQRT1_2, y: Math.sin(yaw) * Math.SQRT1_2, z: Math.SQRT1_2};
  const speed = Number($('speed').value);
  command({throw: {object: $('object').value, direction, speed}}, `throw ${$('object').value}`);
});
$('say').addEventListener('click', () => command({say: {text: $('say-text').value}}, `say "${$('say-text').value}"`));
$('reward').addEventListener('click', () => command({reward: {agent: firstAgent(), value: 1}}, 'reward +1'));
$('punish').addEventListener('click', () => command({reward: {agent: firstAgent(), value: -1}}, 'punish -1'));
$('reset').addEventListener('click', () => command({resetEpisode: {}}, 'reset episode'));
$('place').addEventListener('click', () => {
  const name = $('object').value;
  const entry = objects.get(name);
  const z = entry ? entry.position.z : 0.2;
  command({place: {object: name, position: {x: Number($('place-x').value), y: Number($('place-y').value), z}}},
          `place ${name}`);
});

// --- Replay controls (simserver --replay) ------------------------------------
let seeking = false, replayPaused = false;
function control(body) {
  const id = nextRequest++;
  pending.set(String(id), 'replay');
  send({replayControl: body}, id);
}
$('replay-pause').addEventListener('click', () => {
  replayPaused = !replayPaused;
  control({pause: replayPaused});
  $('replay-pause').textContent = replayPaused ? 'play' : 'pause';
});
$('replay-seek').addEventListener('input', () => { seeking = true; });
$('replay-seek').addEventListener('change', () => {
  seeking = false;
  clearTrails();
  control({seek: Number($('replay-seek').value)});
});
$('replay-speed').addEventListener('change', () => control({speed: Number($('replay-speed').value)}));

// --- The loop ------------------------------------------------------------------
// The scene is drawn when something changed (a percept, the camera, the
// window, a flash), at most once a display frame: an idle page costs nothing.
// ?continuous=1 draws every display frame, to measure how fast it can draw
// (scripts/bench-viewer). Figures for benchmarks and tests: frames drawn, percepts.
window.viewerStats = {framesDrawn: 0, percepts: 0, started: performance.now()};
const continuous = params.get('continuous') === '1';
let dirty = true;
function changed() { dirty = true; }
controls.addEventListener('change', changed);
window.addEventListener('resize', changed);
function draw() {
  requestAnimationFrame(draw);
  window.viewerStats.percepts = percepts;
  if (!dirty && !continuous) return;
  dirty = false;
  updateFollow();
  renderer.render(scene, camera);
  window.viewerStats.framesDrawn += 1;
}
draw();
connect(params.get('token') || '');
