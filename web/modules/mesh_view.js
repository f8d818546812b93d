// A bone model's page (guide chapter III): the mesh orbiting, with a
// wireframe switch; the figures of `mesh info` are on the page itself.
import { showGlb } from './viewer3d.js';

const preview = document.getElementById('preview');
const { viewer, gltf } = await showGlb(preview, preview.dataset.glb);
const wireframe = document.getElementById('wireframe');
wireframe.addEventListener('change', () => gltf && viewer.setWireframe(gltf.scene, wireframe.checked));
document.getElementById('reset-view').addEventListener('click', () => viewer.reframe());
window.vakhumViewer = viewer;
