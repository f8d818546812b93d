// A listing's subset download: the ticked entries as one .zip
// (/api/download.zip?ids=...), streamed by the server.
const button = document.getElementById('download-selected');
const counter = document.getElementById('selected-count');
const all = document.getElementById('select-all');
const picks = () => [...document.querySelectorAll('input.pick')];

function update() {
  const ids = picks().filter((p) => p.checked).map((p) => p.value);
  if (counter) counter.textContent = `${ids.length} selected`;
  if (button) {
    button.disabled = ids.length === 0;
    button.dataset.href = ids.length ? `/api/download.zip?ids=${ids.join(',')}` : '';
  }
}

if (button) {
  document.addEventListener('change', (event) => {
    if (event.target === all) for (const p of picks()) p.checked = all.checked;
    update();
  });
  button.addEventListener('click', () => { if (button.dataset.href) window.location.href = button.dataset.href; });
  update();
}
