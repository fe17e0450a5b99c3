// Builds the self-contained page template: three.js, its core and the orbit
// controls go into the page's import map as data: URLs (a page opened from
// file:// may not load module files), and the viewer script goes inline.
// three.module.js imports './three.core.js', which a data: module cannot
// resolve, so that import is rewritten to a bare name the map also holds.
//
// node make_page.mjs TEMPLATE VIEWER_JS THREE_DIR OUT
import { readFileSync, writeFileSync, renameSync } from 'node:fs';
import { join } from 'node:path';

const [template, viewerScript, threeDir, out] = process.argv.slice(2);
if (!out) {
  console.error('usage: node make_page.mjs TEMPLATE VIEWER_JS THREE_DIR OUT');
  process.exit(2);
}
const read = (p) => readFileSync(p, 'utf8');
const dataUrl = (source) =>
  'data:text/javascript;base64,' + Buffer.from(source, 'utf8').toString('base64');

const core = read(join(threeDir, 'build', 'three.core.js'));
const module = read(join(threeDir, 'build', 'three.module.js'));
const rewritten = module.replaceAll("from './three.core.js'", "from 'three-core'");
if (rewritten === module || rewritten.includes('./three.core.js')) {
  console.error("make_page: three.module.js no longer imports './three.core.js' as expected");
  process.exit(1);
}
const orbit = read(join(threeDir, 'examples', 'jsm', 'controls', 'OrbitControls.js'));
const version = JSON.parse(read(join(threeDir, 'package.json'))).version;

const importMap = JSON.stringify({
  imports: {
    'three': dataUrl(rewritten),
    'three-core': dataUrl(core),
    'three/addons/controls/OrbitControls.js': dataUrl(orbit),
  },
});
let page = read(template);
const fill = (marker, text) => {
  const parts = page.split(marker);
  if (parts.length !== 2) {
    console.error(`make_page: ${template} must hold ${marker} once`);
    process.exit(1);
  }
  page = parts[0] + text + parts[1];
};
fill('@FOOTFALL_IMPORT_MAP@', importMap);
fill('@FOOTFALL_VIEWER_SCRIPT@', read(viewerScript).replaceAll('@THREE_VERSION@', version));
writeFileSync(out + '.tmp', page);
renameSync(out + '.tmp', out);
