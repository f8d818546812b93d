// A bone model's page draws the bone: the canvas is not blank, two camera
// angles (a drag of the orbit) give different pictures, and the wireframe
// switch changes the picture.
import { check, coverage, difference, entryId, ready, run, settledPixels } from './support.mjs';

run('mesh', async ({ page, url, shot }) => {
  const id = await entryId(page, url, 'subject=subject901&kind=mesh&bone=femur&side=right&resolution=medium',
                           (e) => e.format === 'stl');
  await page.goto(`${url}/entries/${id}`);
  await ready(page, '#preview');
  const canvas = '#preview canvas';
  const front = await settledPixels(page, canvas, (p) => coverage(p) > 0.02);
  check('the canvas is not blank: the bone covers part of it', coverage(front) > 0.02, `${coverage(front)}`);
  await shot('front', page.locator('#preview .stage'));

  const box = await page.locator(canvas).boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 250, box.y + box.height / 2 + 40, { steps: 10 });
  await page.mouse.up();
  const turned = await settledPixels(page, canvas, (p) => difference(front, p) > 0.01);
  check('another camera angle gives a different picture', difference(front, turned) > 0.01,
        `${difference(front, turned)}`);
  check('and still shows the bone', coverage(turned) > 0.02);
  await shot('turned', page.locator('#preview .stage'));

  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 6; i += 1) await page.mouse.wheel(0, -300);  // zoom in: the triangles show
  const zoomed = await settledPixels(page, canvas, (p) => difference(turned, p) > 0.01);
  await page.locator('#wireframe').check();
  const wire = await settledPixels(page, canvas, (p) => difference(zoomed, p) > 0.01);
  check('the wireframe switch changes the picture', difference(zoomed, wire) > 0.01, `${difference(zoomed, wire)}`);
  await shot('wireframe', page.locator('#preview .stage'));
  const figures = await page.locator('table.figures th').allTextContents();
  check('the mesh info figures are on the page', figures.includes('facets') && figures.includes('vertices'));
});
