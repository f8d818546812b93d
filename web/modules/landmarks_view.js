// A landmark file's page (guide chapter VII): its points, and the
// anatomical frames built from them (Eq. 10-12, §7.3) as red/green/blue
// axes, drawn on the subject's bone models in the same frame
// (/api/entries/{id}/landmarks.json; the bones' /api/entries/{id}/preview.glb).
// The JSON is in mm, the glTF meshes in metres: the points are scaled to metres.
import { THREE, createViewer, fetchJson, setState } from './viewer3d.js';

const preview = document.getElementById('preview');
const viewer = createViewer(preview.querySelector('.stage'));
const mm = 0.001;

try {
  setState(preview, 'loading');
  const data = await fetchJson(preview.dataset.json);
  const group = new THREE.Group();
  const sphere = new THREE.SphereGeometry(4 * mm, 12, 8);
  const material = new THREE.MeshStandardMaterial({ color: 0xd35400 });
  for (const point of data.points) {
    if (!point.position) continue;
    const dot = new THREE.Mesh(sphere, material);
    dot.position.fromArray(point.position).multiplyScalar(mm);
    dot.name = point.name;
    group.add(dot);
  }
  for (const frame of data.frames) {
    const origin = new THREE.Vector3().fromArray(frame.origin).multiplyScalar(mm);
    [[frame.x, 0xe74c3c], [frame.y, 0x27ae60], [frame.z, 0x2e86de]].forEach(([axis, colour]) => {
      group.add(new THREE.ArrowHelper(new THREE.Vector3().fromArray(axis).normalize(), origin, 60 * mm, colour,
                                      12 * mm, 6 * mm));
    });
  }
  viewer.scene.add(group);
  const bones = await Promise.all((data.meshes || []).map((m) => viewer.load(`/api/entries/${m.id}/preview.glb`)));
  for (const gltf of bones) {
    gltf.scene.traverse((node) => {
      if (node.isMesh) {
        node.material.transparent = true;
        node.material.opacity = 0.55;
      }
    });
    viewer.scene.add(gltf.scene);
  }
  viewer.frame(group, data.frame === 'ct' ? new THREE.Vector3(0, 0, 1) : null);
  setState(preview, 'ready');
  if (data.not_computed && data.not_computed.length) {
    const note = document.createElement('p');
    note.className = 'hint';
    note.textContent = `Frames not built: ${data.not_computed.map((f) => `${f.description} (${f.why})`).join('; ')}.`;
    preview.append(note);
  }
} catch (error) {
  setState(preview, 'error', error.message);
  console.error(error);
}
window.vakhumViewer = viewer;
