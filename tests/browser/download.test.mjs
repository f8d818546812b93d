// Downloads: an entry's file is the bytes of its archive member (read from
// the tree by Python's zipfile, an independent reader), with the sha256 the
// page shows; a subset .zip of ticked entries holds exactly those members.
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { check, entryId, run } from './support.mjs';

const python = '/usr/bin/python3';
const sha256 = (bytes) => createHash('sha256').update(bytes).digest('hex');

/// The sha256 of every member of a zip file (or of ARCHIVE.zip/MEMBER), by Python's zipfile.
function zipSums(file, member = null) {
  const script = `import hashlib, json, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
names = [sys.argv[2]] if len(sys.argv) > 2 else z.namelist()
print(json.dumps({n: hashlib.sha256(z.read(n)).hexdigest() for n in names}))`;
  return JSON.parse(execFileSync(python, ['-c', script, file, ...(member ? [member] : [])]).toString());
}

run('download', async ({ page, url, shot }) => {
  const id = await entryId(page, url, 'subject=subject901&kind=alignment');
  await page.goto(`${url}/entries/${id}`);
  const shownSum = (await page.locator('#sha256').textContent()).trim();
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator('p.download a.button').click()]);
  const bytes = readFileSync(await download.path());
  check('the download matches the sha256 the page shows', sha256(bytes) === shownSum, `${sha256(bytes)} vs ${shownSum}`);
  const entry = await (await page.request.get(`${url}/api/entries/${id}`)).json();
  const member = entry.path.slice(entry.archive.length + 1);
  const truth = zipSums(path.join(process.env.VAKHUM_TREE, entry.archive), member)[member];
  check('and the bytes of the member in the tree (Python zipfile)', truth === shownSum, `${truth}`);

  await page.goto(`${url}/subjects/subject901?section=vakhum_landmarks`);
  const picks = page.locator('input.pick');
  const count = await picks.count();
  await picks.nth(0).check();
  await picks.nth(count - 1).check();
  const ids = [await picks.nth(0).inputValue(), await picks.nth(count - 1).inputValue()];
  await shot('subset');
  const [zip] = await Promise.all([page.waitForEvent('download'), page.locator('#download-selected').click()]);
  const sums = zipSums(await zip.path());
  const expected = await Promise.all(ids.map(async (i) => (await (await page.request.get(`${url}/api/entries/${i}`)).json()).sha256));
  check('the subset .zip holds the two ticked entries with their sha256',
        Object.keys(sums).length === 2 && expected.every((s) => Object.values(sums).includes(s)),
        `${JSON.stringify(sums)} vs ${expected}`);
});
