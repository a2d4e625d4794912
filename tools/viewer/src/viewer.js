// The 3D view of uavsim's reports. The report holds the scene as base64 binary glTF (the
// run's scene.glb) in <script type="application/octet-stream" id="view3d-scene">; this
// shows it on <canvas id="view3d-canvas"> with orbit and zoom, a time slider that moves
// the vehicle and the moving obstacles, and a checkbox per top-level group (object class,
// path, marker). Text from the scenario reaches the page only through textContent.
// Page state for tests and scripts: #view3d gets data-state="ready" (or "no-webgl",
// "error") and data-bbox-w (the world's bounding box, ENU metres, JSON [min, max]) and
// data-vehicle-px (the vehicle's position in page pixels, JSON [x, y]) and data-canvas-px
// (the canvas in page pixels, JSON [left, top, width, height]). The URL fragment
// #t=SECONDS (or #t=end) sets the slider's start.
import {
  AmbientLight,
  AnimationMixer,
  Box3,
  Color,
  DirectionalLight,
  LoopOnce,
  PerspectiveCamera,
  Points,
  PointsMaterial,
  BufferGeometry,
  Float32BufferAttribute,
  Scene,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// Groups drawn but not toggled, and groups hidden at the start.
const HIDDEN_AT_START = new Set(['bounds']);
// The world's bounding box is that of these groups (not the paths: a flight may leave).
const NOT_WORLD = new Set(['vehicle', 'moving obstacles', 'planned path', 'reference',
  'flown path', 'flown paths', 'minimum clearance', 'collisions']);

function decodeBase64(text) {
  const binary = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

function webglAvailable(canvas) {
  try {
    return !!(canvas.getContext('webgl2') || canvas.getContext('webgl'));
  } catch (e) {
    return false;
  }
}

function setMessage(root, text) {
  const p = root.querySelector('.view3d-message');
  if (p) p.textContent = text;
}

function start() {
  const root = document.getElementById('view3d');
  const data = document.getElementById('view3d-scene');
  const canvas = document.getElementById('view3d-canvas');
  if (!root || !data || !canvas) return;
  root.hidden = false;
  // Probe on a spare canvas: a canvas keeps the first context type it was asked for.
  if (!webglAvailable(document.createElement('canvas'))) {
    root.dataset.state = 'no-webgl';
    setMessage(root, 'This browser has no WebGL: the 3D view cannot be drawn. ' +
      'scene.glb beside this report opens in any glTF viewer.');
    canvas.hidden = true;
    return;
  }
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  const scene = new Scene();
  scene.background = new Color(0xf4f6f8);
  scene.add(new AmbientLight(0xffffff, 1.2));
  const sun = new DirectionalLight(0xffffff, 2.0);
  sun.position.set(0.4, 1.0, 0.6);
  scene.add(sun);
  const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 1e5);
  const controls = new OrbitControls(camera, canvas);

  new GLTFLoader().parse(decodeBase64(data.textContent), '', (gltf) => {
    scene.add(gltf.scene);
    const top = gltf.scene.children[0] || gltf.scene;  // the "uavsim" root node
    // Original names (the loader sanitises node names): by object.
    const names = new Map();
    const nodes = gltf.parser.json.nodes || [];
    for (const [object, ref] of gltf.parser.associations) {
      if (ref && ref.nodes !== undefined && nodes[ref.nodes]) names.set(object, nodes[ref.nodes].name || '');
    }
    const nameOf = (o) => names.get(o) || o.name;

    const worldBox = new Box3();
    gltf.scene.updateMatrixWorld(true);
    for (const group of top.children) {
      if (!NOT_WORLD.has(nameOf(group))) worldBox.expandByObject(group);
    }
    // Framed on what stands in the world and the flight (not on the bounds' empty sky).
    const frameBox = new Box3();
    for (const group of top.children) {
      if (nameOf(group) !== 'bounds') frameBox.expandByObject(group);
    }
    const box = !frameBox.isEmpty() ? frameBox : !worldBox.isEmpty() ? worldBox : new Box3().setFromObject(gltf.scene);
    const centre = box.getCenter(new Vector3());
    const size = Math.max(1, box.getSize(new Vector3()).length());
    camera.near = size / 1000;
    camera.far = size * 20;
    // Far enough that the whole box fits the 45° view from above one corner.
    camera.position.set(centre.x - 0.5 * size, centre.y + 0.7 * size, centre.z + 0.75 * size);
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    if (!worldBox.isEmpty()) {
      const lo = worldBox.min, hi = worldBox.max;  // y up: ENU y is -z
      root.dataset.bboxW = JSON.stringify([[lo.x, -hi.z, lo.y], [hi.x, -lo.z, hi.y]]);
    }

    // One checkbox per group.
    const toggles = root.querySelector('.view3d-toggles');
    for (const group of top.children) {
      const label = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = !HIDDEN_AT_START.has(nameOf(group));
      group.visible = box.checked;
      box.addEventListener('change', () => { group.visible = box.checked; render(); });
      label.append(box, document.createTextNode(' ' + nameOf(group)));
      toggles.append(label);
    }
    const info = root.querySelector('.view3d-info');
    for (const group of top.children) {
      for (const child of group.children) {
        if (nameOf(child).startsWith('minimum clearance to ')) info.textContent = nameOf(child);
      }
    }

    // Time: the animation "flight" is in seconds of simulated time.
    const slider = root.querySelector('.view3d-time');
    const timeLabel = root.querySelector('.view3d-time-label');
    const clip = gltf.animations[0];
    const mixer = clip ? new AnimationMixer(gltf.scene) : null;
    const duration = clip ? clip.duration : 0;
    if (mixer) {
      const action = mixer.clipAction(clip);
      action.setLoop(LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
    } else {
      slider.disabled = true;
    }
    let vehicle = null;
    const movers = [];
    gltf.scene.traverse((o) => {
      if (nameOf(o) === 'uav') vehicle = o;
      if (nameOf(o).startsWith('obstacle ')) movers.push(o);
    });
    // The ground under hills and pads: drawn behind them where they meet.
    for (const group of top.children) {
      if (nameOf(group) !== 'ground') continue;
      group.traverse((o) => {
        if (o.material) Object.assign(o.material, { polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
      });
    }
    // A dot of fixed screen size on the vehicle and each moving obstacle: at the scale of a
    // world they are a few pixels wide.
    const dot = (object, colour, px) => {
      const geometry = new BufferGeometry();
      geometry.setAttribute('position', new Float32BufferAttribute([0, 0, 0], 3));
      const material = new PointsMaterial({ color: colour, size: px, sizeAttenuation: false, depthTest: false });
      const points = new Points(geometry, material);
      points.renderOrder = 1;
      object.add(points);
    };
    if (vehicle) dot(vehicle, 0x1f77b4, 14);
    for (const o of movers) dot(o, 0x8c564b, 10);

    function render() {
      renderer.render(scene, camera);
      if (vehicle) {
        const p = vehicle.getWorldPosition(new Vector3()).project(camera);
        const rect = canvas.getBoundingClientRect();
        root.dataset.canvasPx = JSON.stringify([Math.round(rect.left + window.scrollX),
          Math.round(rect.top + window.scrollY), Math.round(rect.width), Math.round(rect.height)]);
        root.dataset.vehiclePx = JSON.stringify([
          Math.round(rect.left + window.scrollX + (p.x + 1) / 2 * rect.width),
          Math.round(rect.top + window.scrollY + (1 - p.y) / 2 * rect.height)]);
      }
    }
    function setTime(t) {
      if (mixer) mixer.setTime(Math.min(Math.max(t, 0), duration));
      timeLabel.textContent = 't = ' + t.toFixed(1) + ' s of ' + duration.toFixed(1) + ' s';
      render();
    }
    slider.addEventListener('input', () => setTime(duration * slider.value / slider.max));
    // Play: simulated time at the wall clock's pace, from the slider's place.
    const play = root.querySelector('.view3d-play');
    let playing = false;
    if (play && mixer) {
      play.addEventListener('click', () => {
        playing = !playing;
        play.textContent = playing ? 'pause' : 'play';
        if (!playing) return;
        let t = duration * slider.value / slider.max;
        if (t >= duration) t = 0;
        let last = performance.now();
        const step = (now) => {
          if (!playing) return;
          t = Math.min(duration, t + (now - last) / 1000);
          last = now;
          slider.value = Math.round(slider.max * t / duration);
          setTime(t);
          if (t < duration) {
            requestAnimationFrame(step);
          } else {
            playing = false;
            play.textContent = 'play';
          }
        };
        requestAnimationFrame(step);
      });
    } else if (play) {
      play.hidden = true;
    }
    controls.addEventListener('change', render);

    const hash = /[#&]t=([0-9.]+|end)/.exec(window.location.hash);
    const t0 = hash ? (hash[1] === 'end' ? duration : Math.min(parseFloat(hash[1]), duration)) : 0;
    slider.value = duration > 0 ? Math.round(slider.max * t0 / duration) : 0;
    setTime(t0);
    root.dataset.state = 'ready';
  }, (error) => {
    root.dataset.state = 'error';
    setMessage(root, 'The 3D scene could not be read: ' + (error && error.message ? error.message : error));
  });
}

if (document.readyState === 'loading') {
  document.addEventListener('DOMContentLoaded', start);
} else {
  start();
}
