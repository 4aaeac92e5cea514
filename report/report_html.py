"""index.html: every table, figure and video of the report on one page (relative paths)."""

import html
import os

from report_format import display_columns

# Checks, once the page has loaded, that every image decoded and every video has its
# metadata; writes the outcome into #load-status (data-status="ok" or "error: ..."), which
# shows nothing unless something did not load.
LOAD_CHECK = """
<script>
function checkMedia() {
  const problems = [];
  for (const img of document.images)
    if (!img.complete || img.naturalWidth === 0) problems.push('image ' + img.getAttribute('src'));
  for (const video of document.querySelectorAll('video'))
    if (video.readyState < 1) problems.push('video ' + video.getAttribute('src'));
  const status = document.getElementById('load-status');
  status.dataset.status = problems.length ? 'error: ' + problems.join(', ') : 'ok';
  status.textContent = problems.length ? 'not loaded: ' + problems.join(', ') : '';
}
function whenVideosReady() {
  const videos = [...document.querySelectorAll('video')];
  const pending = videos.filter(v => v.readyState < 1);
  if (!pending.length) return Promise.resolve();
  return Promise.race([
    Promise.all(pending.map(v => new Promise(done => {
      v.addEventListener('loadedmetadata', done, {once: true});
      v.addEventListener('error', done, {once: true});
    }))),
    new Promise(done => setTimeout(done, 5000))]);
}
window.addEventListener('load', () => whenVideosReady().then(checkMedia));
</script>
"""

# where LOAD_CHECK writes (empty while it checks and when everything loaded)
LOAD_STATUS = "<p id='load-status' data-status='pending'></p>"

STYLE = """
<style>
body { font-family: sans-serif; margin: 2em; max-width: 1400px; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.8em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.35em; text-align: right; }
td { white-space: nowrap; }
.table-scroll { overflow-x: auto; }
.scale { background: #f6f6ee; border: 1px solid #ccb; padding: 0.5em 1em; }
th { background: #eee; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1.5em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
.videos { display: flex; flex-wrap: wrap; gap: 1em; }
.videos figure { margin: 0; }
#load-status { color: #666; font-size: 0.8em; }
</style>
"""


def _table(title, rows, columns, labels=None, level="h3"):
    shown = display_columns(columns, labels)
    # headers may break after an underscore, so that a wide table fits 1400 px unscrolled
    head = "".join("<th>%s</th>" % html.escape(label).replace("_", "_<wbr>") for label, _ in shown)
    # and a "mean ± sd" cell takes two lines (mean, then ± sd), for the same reason
    body = "".join("<tr>%s</tr>" % "".join(
        "<td>%s</td>" % html.escape(cell(r)).replace(" ± ", "<br>± ") for _, cell in shown)
        for r in rows)
    return ("<%s>%s</%s>\n<div class='table-scroll'><table><tr>%s</tr>%s</table></div>\n"
            % (level, html.escape(title), level, head, body))


def _figure(name, caption):
    return ('<figure><img src="figures/%s.png" alt="%s"><figcaption>%s '
            '(<a href="figures/%s.svg">SVG</a>)</figcaption></figure>\n'
            % (name, html.escape(caption), html.escape(caption), name))


def _video(setup, out_dir):
    src = os.path.relpath(setup.video, out_dir)
    # the same trial in the interactive viewer (`swarmsense view`), when the campaign wrote it
    viewer = os.path.join(os.path.dirname(setup.video), "best.html")
    link = (' &middot; <a class="viewer" href="%s">interactive viewer</a>'
            % html.escape(os.path.relpath(viewer, out_dir)) if os.path.isfile(viewer) else "")
    return ('<figure><video controls muted preload="auto" width="480" src="%s"></video>'
            '<figcaption>%s: run %d, post-evaluation sample 0%s</figcaption></figure>\n'
            % (html.escape(src), html.escape(setup.name), setup.best_run, link))


def page(campaign_dir, out_dir, setups, tables, columns, titles, notes, figures, labels=None,
         summary=(), compute=""):
    """The whole page as text: a header with the campaign's scale beside the thesis' and its
    compute time, then every table, figure and video."""
    labels = labels or {}
    parts = ["<!DOCTYPE html>\n<html><head><meta charset='utf-8'>",
             "<title>swarmsense campaign report</title>", STYLE, "</head><body>",
             "<h1>Campaign report: %s</h1>" % html.escape(os.path.basename(campaign_dir)),
             "<p>%d setups, %d runs in all. Fitness of each run's best genome is its mean over "
             "the run's post-evaluation samples; the thesis' values (Rodrigues 2015) stand "
             "beside ours.</p>" % (len(setups), sum(len(s.runs) for s in setups))]
    if "scale" in tables:
        parts.append("<div class='scale' id='scale'>")
        parts.append(_table(titles["scale"], tables["scale"], columns["scale"],
                            labels.get("scale"), level="h2"))
        parts.extend("<p>%s</p>" % html.escape(line) for line in summary)
        parts.append("<p id='compute'>%s</p>" % html.escape(compute))
        parts.append('<p>%s <a href="scale.csv">scale.csv</a> &middot; '
                     '<a href="scale.md">scale.md</a></p></div>'
                     % html.escape(notes["scale"].replace(" " + compute, "")))
    parts.append("<h2>Tables</h2>")
    for name, rows in tables.items():
        if name == "scale":
            continue
        parts.append(_table(titles[name], rows, columns[name], labels.get(name)))
        parts.append('<p>%s <a href="%s.csv">%s.csv</a> &middot; <a href="%s.md">%s.md</a></p>'
                     % (html.escape(notes[name]), name, name, name, name))
    parts.append("<h2>Figures</h2>")
    parts.extend(_figure(name, caption) for name, caption in figures)
    videos = [s for s in setups if s.video]
    if videos:
        parts.append("<h2>Best controller of each setup</h2><div class='videos'>")
        parts.extend(_video(s, out_dir) for s in videos)
        parts.append("</div>")
    parts.append(LOAD_STATUS)
    parts.append(LOAD_CHECK)
    parts.append("</body></html>\n")
    return "\n".join(parts)
