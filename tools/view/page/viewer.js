// The fovea viewer's page (docs/viewer.md): state frames as JSON text, figures as binary frames
// with a 16-byte header, and commands back to the run as JSON text.
const order = [
  'top', 'ObstacleMap', 'VisionObstacleLayer', 'StaticObstacleLayer', 'TeammateObstacleLayer', 'EntropyMap', 'camera',
  'vision'
];
const captions = {
  top: 'top view',
  ObstacleMap: 'fused map',
  VisionObstacleLayer: 'vision layer',
  StaticObstacleLayer: 'static layer',
  TeammateObstacleLayer: 'teammate layer',
  EntropyMap: 'entropy map and gaze candidates',
  camera: 'camera image',
  vision: 'camera image with the scan grid, percepts, field boundary (yellow) and lines (blue)',
};
const $ = (id) => document.getElementById(id);
const canvases = new Map();
let robot = 0;
let sliderHeld = false;
let last = null;

// What a test reads through the DevTools protocol.
window.fovea = {
  states: 0,
  images: 0,
  state: null,
  replies: []
};

const socket = new WebSocket(`ws://${location.host}/ws`);
socket.binaryType = 'arraybuffer';
const send = (message) => {
  if (socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(message));
};

socket.addEventListener('open', () => {
  $('status').textContent = 'connected';
});
socket.addEventListener('close', () => {
  $('status').textContent = 'disconnected (the run has ended?)';
});
socket.addEventListener('message', (event) => {
  if (typeof event.data === 'string') {
    const message = JSON.parse(event.data);
    if (message.type === 'error' || message.type === 'ok') return reply(message);
    return showState(message);
  }
  showImage(event.data);
});

function reply(message) {
  window.fovea.replies.push(message);
  const item = document.createElement('li');
  item.className = message.type;
  item.textContent = `${message.type}: ${message.message}`;
  $('messages').prepend(item);
  while ($('messages').children.length > 8) $('messages').lastChild.remove();
}

function canvasFor(name) {
  if (canvases.has(name)) return canvases.get(name);
  const figure = document.createElement('figure');
  const canvas = document.createElement('canvas');
  canvas.id = `figure-${name}`;
  const caption = document.createElement('figcaption');
  caption.textContent = captions[name] ?? name;
  figure.append(canvas, caption);
  figure.style.order = String(order.indexOf(name) < 0 ? order.length : order.indexOf(name));
  $('figures').append(figure);
  canvases.set(name, canvas);
  return canvas;
}

async function showImage(buffer) {
  const header = new DataView(buffer, 0, 16);
  const kind = header.getUint8(0);
  const from = header.getUint8(1);
  const nameLength = header.getUint16(2, true);
  if (kind !== 1 || from !== robot) return;
  const name = new TextDecoder().decode(new Uint8Array(buffer, 16, nameLength));
  const bitmap = await createImageBitmap(new Blob([new Uint8Array(buffer, 16 + nameLength)], {type: 'image/png'}));
  const canvas = canvasFor(name);
  if (canvas.width !== bitmap.width || canvas.height !== bitmap.height) {
    canvas.width = bitmap.width;
    canvas.height = bitmap.height;
  }
  canvas.getContext('2d').drawImage(bitmap, 0, 0);
  bitmap.close();
  window.fovea.images += 1;
}

function showState(state) {
  last = state;
  window.fovea.state = state;
  window.fovea.states += 1;
  const time = state.time === null ? '' : `, t = ${state.time.toFixed(2)} s`;
  $('status').textContent =
      `cycle ${state.cycle}${time}${state.paused ? ' (paused)' : ''}${state.atEnd ? ', end of log' : ''}`;
  const select = $('robot');
  if (select.options.length !== state.robots.length) {
    select.replaceChildren(...state.robots.map((r, i) => new Option(r.name, String(i))));
    select.value = String(robot);
  }
  if (state.seek) {
    const slider = $('slider');
    slider.hidden = false;
    slider.min = String(state.seek.first);
    slider.max = String(state.seek.last);
    if (!sliderHeld) slider.value = String(state.cycle);
  }
  $('control').hidden = !state.control;
  const mine = state.robots[robot] ?? state.robots[0];
  drawTiming(mine.timing);
  showMetrics(mine.metrics);
}

function drawTiming(timing) {
  const canvas = $('timing');
  const rows = [{name: 'whole cycle', mean: timing.cycle.mean, max: timing.cycle.max}, ...timing.modules];
  const rowHeight = 14;
  canvas.height = rows.length * rowHeight + 20;
  const g = canvas.getContext('2d');
  g.fillStyle = '#2a2a2a';
  g.fillRect(0, 0, canvas.width, canvas.height);
  const left = 170;
  const width = canvas.width - left - 10;
  const budget = timing.budget;
  const x = (seconds) => left + Math.min(1, seconds / budget) * width;
  g.font = '11px sans-serif';
  rows.forEach((row, i) => {
    const y = i * rowHeight + 2;
    g.fillStyle = '#ccc';
    g.fillText(row.name, 4, y + 10);
    g.fillStyle = row.max > budget ? '#e55' : '#5a8';
    g.fillRect(left, y + 2, Math.max(1, x(row.mean) - left), rowHeight - 4);
    g.fillStyle = '#fd6';
    g.fillRect(x(row.max) - 1, y + 1, 2, rowHeight - 2);
  });
  g.strokeStyle = '#e55';
  g.beginPath();
  g.moveTo(left + width, 0);
  g.lineTo(left + width, canvas.height);
  g.stroke();
  g.fillStyle = '#ccc';
  g.fillText(
      `bar: mean, tick: max; full width = ${(budget * 1000).toFixed(0)} ms budget; ${timing.overruns} overruns`, 4,
      canvas.height - 5);
}

function showMetrics(metrics) {
  const rows = [];
  const walk = (value, prefix) => {
    if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
      for (const [key, inner] of Object.entries(value)) walk(inner, prefix ? `${prefix}.${key}` : key);
    } else if (typeof value === 'number') {
      rows.push([prefix, Number.isInteger(value) ? String(value) : value.toFixed(3)]);
    } else if (typeof value === 'boolean') {
      rows.push([prefix, String(value)]);
    }
  };
  walk(metrics, '');
  $('metrics').replaceChildren(...rows.map(([key, value]) => {
    const tr = document.createElement('tr');
    tr.append(
        Object.assign(document.createElement('td'), {textContent: key}),
        Object.assign(document.createElement('td'), {textContent: value}));
    return tr;
  }));
}

$('play').addEventListener('click', () => send({type: 'play'}));
$('pause').addEventListener('click', () => send({type: 'pause'}));
$('step').addEventListener('click', () => send({type: 'step'}));
$('robot').addEventListener('change', (event) => {
  robot = Number(event.target.value);
  send({type: 'robot', robot});
  if (last) showState(last);
});
$('slider').addEventListener('input', () => {
  sliderHeld = true;
});
$('slider').addEventListener('change', (event) => {
  sliderHeld = false;
  send({type: 'seek', cycle: Number(event.target.value)});
});
$('control').addEventListener('submit', (event) => {
  event.preventDefault();
  send({type: 'set', robot, module: $('module').value, parameter: $('parameter').value, value: $('value').value});
});
