// A CT slice's page (Figure 1): the position slider changes the slice, a
// bone's contour is overlaid in colour, and the overlay follows the slider.
import { check, colouredFraction, difference, entryId, pixels, ready, run } from './support.mjs';

async function moveTo(page, fraction) {
  const before = await page.locator('#slice').getAttribute('src');
  await page.locator('#position').evaluate((input, f) => {
    input.value = Number(input.min) + f * (Number(input.max) - Number(input.min));
    input.dispatchEvent(new Event('input', { bubbles: true }));
  }, fraction);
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
  await moveTo(page, 0.5);
  const middle = await pixels(page, '#slice', 200, 200);
  await moveTo(page, 0.3);
  const other = await pixels(page, '#slice', 200, 200);
  check('the slider changes the slice', difference(middle, other) > 0.02, `${difference(middle, other)}`);

  const overlays = await page.locator('#overlay option').allTextContents();
  const femur = overlays.findIndex((o) => /femur/.test(o) && /right/.test(o));
  check('the bones of the subject are offered as overlays', femur > 0, JSON.stringify(overlays));
  await page.locator('#overlay').selectOption({ index: femur });
  await page.waitForFunction(() => /overlay=/.test(document.getElementById('slice').dataset.src || ''));
  await ready(page, '#preview');
  const drawn = await pixels(page, '#slice', 200, 200);
  check('the femur contour is drawn in colour', colouredFraction(drawn) > 0.002, `${colouredFraction(drawn)}`);
  await shot('overlay', page.locator('.slice'));
  await moveTo(page, 0.5);
  const followed = await pixels(page, '#slice', 200, 200);
  check('the overlay follows the slider: still drawn, elsewhere', colouredFraction(followed) > 0.002 &&
        difference(drawn, followed) > 0.01, `${colouredFraction(followed)} ${difference(drawn, followed)}`);
  await shot('overlay-moved', page.locator('.slice'));
});
