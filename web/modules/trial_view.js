// A PGD trial's page (guide chapter VI): the trial's glTF animation
// (/api/pgd/{id}/animation.glb: the §6.1 segments or the bones moved by
// Eq. 9, optionally smoothed), with play/pause and a timeline scrubber, and
// the joint angles (/api/pgd/{id}/angles.json, Grood & Suntay) plotted with
// uPlot, a line at the animation's time.
import uPlot from 'uplot';
import { THREE, createViewer, fetchJson, setState } from './viewer3d.js';

const preview = document.getElementById('preview');
const id = preview.dataset.id;
const viewer = createViewer(preview.querySelector('.stage'));
const play = document.getElementById('play');
const scrubber = document.getElementById('scrubber');
const timeText = document.getElementById('time');
const style = document.getElementById('style');
const smoothed = document.getElementById('smoothed');
const state = { mixer: null, action: null, duration: 0, playing: true, scene: null, charts: [] };

function time() { return state.action ? state.action.time : 0; }

function showTime() {
  const t = time();
  timeText.value = `${t.toFixed(2)} s`;
  timeText.textContent = timeText.value;
  preview.dataset.time = t.toFixed(4);
  if (state.duration > 0 && document.activeElement !== scrubber) {
    scrubber.value = Math.round((t / state.duration) * Number(scrubber.max));
  }
  for (const chart of state.charts) chart.redraw(false, false);
}

// The camera follows the subject across the laboratory: it moves with the
// centre of the humanoid's bounding box.
const box = new THREE.Box3();
const part = new THREE.Box3();
const centre = new THREE.Vector3();
let followed = null;
/// The centre of what is drawn: the visible meshes only (the humanoid's other nodes do not count).
function drawnCentre() {
  box.makeEmpty();
  state.scene.updateMatrixWorld(true);
  state.scene.traverseVisible((node) => {
    if (!node.isMesh) return;
    if (!node.geometry.boundingBox) node.geometry.computeBoundingBox();
    box.union(part.copy(node.geometry.boundingBox).applyMatrix4(node.matrixWorld));
  });
  return box.getCenter(centre);
}
/// Moves the camera and its target by the centre's motion since the last call;
/// `recentre`: onto the centre (a newly loaded scene).
function follow(recentre = false) {
  if (!state.scene) return;
  drawnCentre();
  const from = recentre ? viewer.controls.target : followed;
  if (from) {
    const delta = centre.clone().sub(from);
    viewer.camera.position.add(delta);
    viewer.controls.target.add(delta);
  }
  followed = centre.clone();
}

viewer.onFrame((dt) => {
  if (!state.mixer) return;
  if (state.playing) state.mixer.update(dt);
  follow();
  showTime();
});

function seek(t) {
  if (!state.action) return;
  state.action.time = Math.min(Math.max(t, 0), state.duration);
  state.mixer.update(0);
  showTime();
}

async function load() {
  const keep = time();
  setState(preview, 'loading');
  const query = new URLSearchParams({ bones: style.value });
  if (smoothed.checked) query.set('smooth', '6');
  try {
    const gltf = await viewer.load(`/api/pgd/${id}/animation.glb?${query}`);
    if (state.scene) viewer.scene.remove(state.scene);
    const first = !state.scene;
    state.scene = gltf.scene;
    viewer.scene.add(gltf.scene);
    state.mixer = new THREE.AnimationMixer(gltf.scene);
    const clip = gltf.animations[0];
    if (!clip) throw new Error('the animation has no clip');
    state.duration = clip.duration;
    state.action = state.mixer.clipAction(clip);
    state.action.play();
    seek(keep);
    if (first) viewer.frame(gltf.scene, new THREE.Vector3(0, 1, 0));
    follow(true);
    preview.dataset.duration = state.duration.toFixed(4);
    setState(preview, 'ready');
  } catch (error) {
    setState(preview, 'error', error.message);
    console.error(error);
  }
}

play.addEventListener('click', () => {
  state.playing = !state.playing;
  play.textContent = state.playing ? 'Pause' : 'Play';
});
scrubber.addEventListener('input', () => seek((Number(scrubber.value) / Number(scrubber.max)) * state.duration));
style.addEventListener('change', load);
smoothed.addEventListener('change', load);

/// A uPlot plugin drawing the animation's time as a vertical line.
const timeLine = {
  hooks: {
    draw: [(u) => {
      const x = u.valToPos(time(), 'x', true);
      const ctx = u.ctx;
      ctx.save();
      ctx.strokeStyle = '#c0392b';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(x, u.bbox.top);
      ctx.lineTo(x, u.bbox.top + u.bbox.height);
      ctx.stroke();
      ctx.restore();
    }],
  },
};

async function plotAngles() {
  const box = document.getElementById('angles');
  try {
    const angles = await fetchJson(`/api/pgd/${id}/angles.json`);
    const colours = { flexion: '#1f77b4', adduction: '#2ca02c', rotation: '#9467bd' };
    for (const joint of ['hip', 'knee', 'ankle']) {
      const series = [{ label: 'time (s)' }];
      const data = [angles.time_s];
      for (const side of ['r', 'l']) {
        const j = angles.joints[`${joint}_${side}`];
        if (!j) continue;
        for (const component of angles.components) {
          series.push({ label: `${side === 'r' ? 'right' : 'left'} ${component}`, stroke: colours[component],
                        dash: side === 'l' ? [6, 4] : undefined, width: 1.5 });
          data.push(j[component]);
        }
      }
      if (data.length === 1) continue;
      const figure = document.createElement('figure');
      figure.className = 'chart';
      const caption = document.createElement('figcaption');
      caption.textContent = `${joint[0].toUpperCase()}${joint.slice(1)}`;
      figure.append(caption);
      box.append(figure);
      const width = Math.max(300, Math.min(box.clientWidth || 900, 900));
      state.charts.push(new uPlot({ width, height: 200, series, plugins: [timeLine], scales: { x: { time: false } },
                                    axes: [{ label: 'time (s)' }, { label: 'degrees' }], legend: { live: false } },
                                  data, figure));
    }
    box.dataset.state = 'ready';
  } catch (error) {
    box.dataset.state = 'error';
    box.textContent = `The joint angles could not be computed: ${error.message}`;
    console.warn(error.message);
  }
}

await Promise.all([load(), plotAngles()]);
window.vakhumViewer = viewer;
window.vakhumTrial = { seek, state };
