// A subject's full skeleton (guide chapter V): the bones of both CT
// datasets in the upper one's frame (/api/subjects/{subject}/skeleton.glb,
// y up), loaded when asked for (it is the largest preview).
import { THREE, showGlb } from './viewer3d.js';

const preview = document.getElementById('skeleton');
const button = document.getElementById('show-skeleton');
if (preview && button) {
  button.addEventListener('click', async () => {
    button.disabled = true;
    preview.querySelector('.stage').hidden = false;
    const { viewer } = await showGlb(preview, preview.dataset.glb, { up: new THREE.Vector3(0, 1, 0) });
    window.vakhumSkeleton = viewer;
  }, { once: true });
}
