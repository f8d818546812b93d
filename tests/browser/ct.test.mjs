// A CT slice's page (Figure 1): the position slider changes the slice, a
// bone's contour is overlaid in colour, and the overlay follows the slider.
// The frontal (coronal) plane's position is its y in the CT frame; the femur
// is cut where its bounding box (the catalog's mesh figures) says it is.
import { check, colouredFraction, difference, entryId, pixels, ready, run } from './support.mjs';

async function moveTo(page, mm) {
  const before = await page.locator('#slice').getAttribute('src');
  await page.locator('#position').evaluate((input, at) => {
    input.value = String(at);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  }, mm);
  await page.waitForFunction((b) => {
    const img = document.getElementById('slice');
    return img.dataset.src && img.dataset.src !== b && img.complete;
  }, before);
  await ready(page, '#preview');
}

run('ct', async ({ page, url, shot }) => {
  const id = await entryId(page, url, 'subject=subject901&kind=ct', (e) => e.dataset === 1);
  await page.goto(`${url}/entries/${id}`);
  await ready(page, '#preview');
  await page.locator('#plane').selectOption('coronal');
  await ready(page, '#preview');

  const overlays = await page.locator('#overlay option').evaluateAll((options) =>
    options.map((o) => ({ value: o.value, text: o.textContent })));
  const femur = overlays.find((o) => /femur/.test(o.text) && /right/.test(o.text));
  check('the bones of the subject are offered as overlays', Boolean(femur), JSON.stringify(overlays));
  const box = (await (await page.request.get(`${url}/api/entries/${femur.value}`)).json()).figures.bounding_box;
  const y = (box.min[1] + box.max[1]) / 2;

  await moveTo(page, y - 30);
  const front = await pixels(page, '#slice', 200, 200);
  await moveTo(page, y);
  const middle = await pixels(page, '#slice', 200, 200);
  check('the slider changes the slice', difference(front, middle) > 0.01, `${difference(front, middle)}`);

  await page.locator('#overlay').selectOption(femur.value);
  await page.waitForFunction(() => /overlay=/.test(document.getElementById('slice').dataset.src || ''));
  await ready(page, '#preview');
  const drawn = await pixels(page, '#slice', 200, 200);
  check('the femur contour is drawn in colour', colouredFraction(drawn) > 0.002, `${colouredFraction(drawn)}`);
  await shot('overlay', page.locator('.slice'));
  await moveTo(page, y + 8);
  const followed = await pixels(page, '#slice', 200, 200);
  check('the overlay follows the slider: still drawn, elsewhere', colouredFraction(followed) > 0.002 &&
        difference(drawn, followed) > 0.005, `${colouredFraction(followed)} ${difference(drawn, followed)}`);
  await shot('overlay-moved', page.locator('.slice'));
  await page.locator('#window').selectOption('soft');
  await ready(page, '#preview');
  const soft = await pixels(page, '#slice', 200, 200);
  check('the soft-tissue window changes the picture', difference(followed, soft) > 0.01, `${difference(followed, soft)}`);
});
