// The 3D stage of the website's previews: a three.js renderer, an orbiting
// camera (OrbitControls) and a glTF loader. The preview modules (mesh_view,
// fe_view, trial_view, landmarks_view, skeleton_view) build on it.
// The canvas keeps its drawing buffer so that the browser tests can read it.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

export { THREE };

/// Marks a preview's state for the user and the tests: "loading", "ready", "error".
export function setState(element, state, message = '') {
  element.dataset.state = state;
  let note = element.querySelector(':scope > .state');
  if (!note) {
    note = document.createElement('p');
    note.className = 'state';
    element.prepend(note);
  }
  note.textContent = state === 'loading' ? 'Loading…' : state === 'error' ? `The preview failed: ${message}` : '';
  note.hidden = state === 'ready';
}

/// Fetches JSON, with the server's {"error": ...} as the message of a failure.
export async function fetchJson(url) {
  const response = await fetch(url);
  if (!response.ok) {
    let message = `${response.status} ${response.statusText}`;
    try { message = (await response.json()).error || message; } catch { /* not JSON */ }
    throw new Error(`${url}: ${message}`);
  }
  return response.json();
}

export function createViewer(stage) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const width = stage.clientWidth || 800;
  const height = stage.clientHeight || 480;
  renderer.setSize(width, height);
  stage.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf2f3f5);
  const camera = new THREE.PerspectiveCamera(35, width / height, 0.001, 100);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.6));
  const light = new THREE.DirectionalLight(0xffffff, 1.8);
  light.position.set(0.5, 1, 2);
  camera.add(light);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  const callbacks = [];
  const timer = new THREE.Timer();
  renderer.setAnimationLoop((timestamp) => {
    timer.update(timestamp);
    const dt = timer.getDelta();
    for (const callback of callbacks) callback(dt);
    controls.update();
    renderer.render(scene, camera);
  });
  new ResizeObserver(() => {
    const w = stage.clientWidth, h = stage.clientHeight;
    if (!w || !h) return;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }).observe(stage);

  let framed = null;
  /// Points the camera at `object`: `up` the world axis drawn upwards (default:
  /// the longest extent, a bone's length), looking along the shortest extent.
  function frame(object, up = null) {
    const box = new THREE.Box3().setFromObject(object);
    if (box.isEmpty()) return;
    const size = box.getSize(new THREE.Vector3());
    const centre = box.getCenter(new THREE.Vector3());
    const axes = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
    const order = [0, 1, 2].sort((a, b) => size.getComponent(b) - size.getComponent(a));
    const upAxis = up ? up.clone().normalize() : axes[order[0]];
    let view = axes[order[2]].clone();
    if (Math.abs(view.dot(upAxis)) > 0.9) view = axes[order[1]].clone();
    const radius = Math.max(size.length() / 2, 1e-4);
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)) * 1.05;
    camera.up.copy(upAxis);
    camera.position.copy(centre).addScaledVector(view.negate(), distance);
    camera.near = distance / 100;
    camera.far = distance * 100;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    framed = { object, up };
  }
  function reframe() { if (framed) frame(framed.object, framed.up); }

  const loader = new GLTFLoader();
  const wireColour = new THREE.Color(0x2b4a6f);
  function load(url) {
    return new Promise((resolve, reject) => loader.load(url, resolve, undefined, (error) => {
      reject(new Error(`${url}: ${error.message || error}`));
    }));
  }
  /// Wireframe on or off; a mesh without vertex colours is drawn in dark
  /// lines, so that a dense mesh does not look the same as its surface.
  function setWireframe(object, on) {
    object.traverse((node) => {
      if (!node.isMesh) return;
      for (const material of [].concat(node.material)) {
        if (!material.userData.colour) material.userData.colour = material.color.clone();
        material.wireframe = on;
        if (!material.vertexColors) material.color.copy(on ? wireColour : material.userData.colour);
      }
    });
  }
  return { THREE, scene, camera, controls, renderer, frame, reframe, load, setWireframe,
           onFrame: (callback) => callbacks.push(callback) };
}

/// Opens a mesh preview (.glb) on the element's .stage; returns the viewer and the glTF.
export async function showGlb(preview, url, options = {}) {
  setState(preview, 'loading');
  const viewer = createViewer(preview.querySelector('.stage'));
  try {
    const gltf = await viewer.load(url);
    viewer.scene.add(gltf.scene);
    viewer.frame(gltf.scene, options.up || null);
    setState(preview, 'ready');
    return { viewer, gltf };
  } catch (error) {
    setState(preview, 'error', error.message);
    console.error(error);
    return { viewer, gltf: null };
  }
}
