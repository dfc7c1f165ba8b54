"""The browser viewer (viewer/, served by dacrt-server at /) in a real Chromium: Debian's, driven by Playwright
through executable_path (no browser download), against the real dacrt-server with a token on a free port.

One server and one page for the module, the tests in order as a user goes: the token, a scene dropped on the
page, a refused field, an ours and an afra job through the form followed live, the job view's charts against
stats.json, the comparison (the afra-vs-ours difference all zero), accuracy vs time, a phone-width window, and
an unreachable server. Screenshots of every view go to $DACRT_VIEWER_SCREENSHOTS (default build/viewer-screenshots).
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from dacrt import LocalServer

from .conftest import REPO
from .scenes import write_quad_gltf

playwright_sync = pytest.importorskip("playwright.sync_api")

TOKEN = "viewer-test-token"
CHROMIUM = os.environ.get("DACRT_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
SCREENSHOTS = Path(os.environ.get("DACRT_VIEWER_SCREENSHOTS") or REPO / "build" / "viewer-screenshots")
# Small enough for a 2-core machine, large enough that the screenshots show the Cornell box.
JOB = {"width": "160", "height": "120", "spp": "16", "bounces": "3"}
GUARD_MS = 120_000  # a guard against a hang, not a measure

state: dict[str, Any] = {}


@pytest.fixture(scope="module")
def server(server_binary: Path, tmp_path_factory: pytest.TempPathFactory) -> Iterator[LocalServer]:
    data = tmp_path_factory.mktemp("viewer-server") / "data"
    with LocalServer(server_binary, data_dir=data, token=TOKEN, extra_args=["--workers", "2"]) as running:
        yield running


@pytest.fixture(scope="module")
def api(server: LocalServer) -> Iterator[httpx.Client]:
    """The raw API, for the numbers the page must show (stats.json as the server sends it)."""
    with httpx.Client(base_url=server.url, headers={"Authorization": f"Bearer {TOKEN}"}, timeout=30) as client:
        yield client


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    if not Path(CHROMIUM).is_file():
        pytest.skip(f"no Chromium at {CHROMIUM}: apt-get install chromium (scripts/install_dependencies.sh does)")
    with playwright_sync.sync_playwright() as p:
        launched = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield launched
        launched.close()


@pytest.fixture(scope="module")
def page(browser: Any, server: LocalServer) -> Iterator[Any]:
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    opened = context.new_page()
    errors: list[str] = []
    opened.on("pageerror", lambda error: errors.append(str(error)))
    opened.set_default_timeout(GUARD_MS)
    opened.goto(server.url + "/")
    yield opened
    context.close()
    assert not errors, f"script errors on the page: {errors}"


def shot(page: Any, name: str) -> None:
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SCREENSHOTS / f"{name}.png"), full_page=True)


def attrs(page: Any, selector: str, *names: str) -> list[list[str]]:
    return list(page.eval_on_selector_all(
        selector, "(els, names) => els.map(e => names.map(n => e.getAttribute(n)))", list(names)))


def test_the_page_asks_for_the_token_and_keeps_it_in_the_session(page: Any, server: LocalServer) -> None:
    banner = page.locator("#banner")
    banner.wait_for(state="visible")
    assert "refuses" in banner.inner_text() and "token" in banner.inner_text()
    shot(page, "0-token-refused")
    page.fill("#token", TOKEN)
    page.click("#token-save")
    page.locator("#submit-form").wait_for()
    assert banner.is_hidden()
    assert page.evaluate("sessionStorage.getItem('dacrt-token')") == TOKEN
    # The scene list came from the API with the token: the built-in scene is there, ready to render.
    assert "cornell" in page.locator("#field-sceneId").inner_text()


def test_a_gltf_with_its_buffer_dropped_on_the_page_is_uploaded(page: Any, api: httpx.Client, tmp_path: Path) -> None:
    write_quad_gltf(tmp_path, buffer_uri="quad.bin")
    files = [{"name": f.name, "data": base64.b64encode(f.read_bytes()).decode()}
             for f in (tmp_path / "scene.gltf", tmp_path / "quad.bin")]
    page.evaluate("""files => {
        const transfer = new DataTransfer();
        for (const f of files) {
            const bytes = Uint8Array.from(atob(f.data), c => c.charCodeAt(0));
            transfer.items.add(new File([bytes], f.name));
        }
        const zone = document.querySelector('#drop-zone');
        zone.dispatchEvent(new DragEvent('dragover', {dataTransfer: transfer, bubbles: true, cancelable: true}));
        zone.dispatchEvent(new DragEvent('drop', {dataTransfer: transfer, bubbles: true, cancelable: true}));
    }""", files)
    status = page.locator(".upload-status[data-scene-id]")
    status.wait_for()
    scene_id = status.get_attribute("data-scene-id")
    scene = api.get(f"/v1/scenes/{scene_id}").json()
    assert scene["triangles"] == "2"
    assert f"{scene['name']}" in status.inner_text() and "2 triangles" in status.inner_text()
    # The new scene is chosen in the form.
    assert page.locator("#field-sceneId").input_value() == scene_id
    shot(page, "1-uploaded")


def test_a_bad_field_shows_the_servers_message_at_that_field(page: Any, api: httpx.Client) -> None:
    page.select_option("#field-sceneId", "cornell")
    page.fill("#field-width", "0")
    page.click("#submit-job")
    error = page.locator("#field-width-error")
    error.wait_for(state="visible")
    expected = api.post("/v1/jobs", json={"sceneId": "cornell", "width": 0}).json()["error"]
    assert expected["field"] == "width"
    assert error.inner_text() == expected["message"]
    assert page.get_attribute("#field-width", "aria-invalid") == "true"
    shot(page, "2-bad-field")
    # A nested field (environment.radiance.x) is shown at the sky input.
    page.fill("#field-width", JOB["width"])
    page.fill("#field-environment", "-1")
    page.click("#submit-job")
    sky = page.locator("#field-environment-error")
    sky.wait_for(state="visible")
    assert sky.inner_text().startswith("environment.radiance.x: ")
    assert page.locator("#field-width-error").inner_text() == ""
    page.fill("#field-environment", "0")


def test_ours_and_afra_through_the_form_reach_100_percent_live(page: Any, api: httpx.Client) -> None:
    page.evaluate("window.__notReloaded = true")
    for field, value in JOB.items():
        page.fill(f"#field-{field}", value)
    ids: dict[str, str] = {}
    for method in ("ours", "afra"):
        page.select_option("#field-method", method)
        page.click("#submit-job")
        page.locator(f"#form-done:has-text('submitted {method}')").wait_for()
        ids[method] = page.eval_on_selector(
            f"#jobs-table tr[data-method={method}]", "row => row.dataset.jobId")
    state["ids"] = ids
    fractions: dict[str, set[float]] = {m: set() for m in ids}
    deadline = time.monotonic() + GUARD_MS / 1000
    while time.monotonic() < deadline:
        rows = {m: attrs(page, f"tr[data-job-id='{i}']", "data-state") for m, i in ids.items()}
        for m, i in ids.items():
            for (value,) in attrs(page, f"tr[data-job-id='{i}'] progress", "data-fraction"):
                fractions[m].add(float(value))
        if all(r and r[0][0] == "JOB_STATE_SUCCEEDED" for r in rows.values()):
            break
        time.sleep(0.02)
    for method, job_id in ids.items():
        row = page.locator(f"tr[data-job-id='{job_id}']")
        assert row.get_attribute("data-state") == "JOB_STATE_SUCCEEDED", method
        assert page.eval_on_selector(f"tr[data-job-id='{job_id}'] progress", "p => p.value") == 1.0
        assert "100 %" in row.locator(".progress-text").inner_text()
        # Live: the job's server-sent events reached the page (queued, running, ..., succeeded), no reload.
        assert int(row.get_attribute("data-events") or 0) >= 2, method
        assert max(fractions[method]) == 1.0
        assert api.get(f"/v1/jobs/{job_id}").json()["state"] == "JOB_STATE_SUCCEEDED"
    assert page.evaluate("window.__notReloaded") is True
    shot(page, "3-jobs")


def test_the_job_view_charts_carry_the_values_of_stats_json(page: Any, api: httpx.Client) -> None:
    job_id = state["ids"]["ours"]
    page.click(f"tr[data-job-id='{job_id}'] a")
    page.locator("[data-chart=time-per-bounce] rect[data-part=trace]").first.wait_for()
    stats = api.get(f"/v1/jobs/{job_id}/stats.json").json()
    bounces = stats["bounces"]
    trace = attrs(page, "[data-chart=time-per-bounce] rect[data-part=trace]", "data-bounce", "data-ms")
    assert [(int(b), float(ms)) for b, ms in trace] == [(b["bounce"], b["trace_ms"]) for b in bounces]
    shade = attrs(page, "[data-chart=time-per-bounce] rect[data-part=shade]", "data-ms")
    assert [float(ms) for (ms,) in shade] == [b["shade_ms"] for b in bounces]
    for kind, field in (("camera", "primary_rays"), ("secondary", "secondary_rays"), ("shadow", "shadow_rays")):
        rays = attrs(page, f"[data-chart=rays-per-bounce] rect[data-kind={kind}]", "data-rays")
        assert [int(r) for (r,) in rays] == [b[field] for b in bounces], kind
    for test, field in (("ray/box", "ray_box_tests"), ("ray/triangle", "ray_triangle_tests")):
        tests = attrs(page, f"[data-chart=tests-per-bounce] rect[data-test='{test}']", "data-tests")
        assert [int(t) for (t,) in tests] == [b[field] for b in bounces], test
    rates = attrs(page, "[data-chart=rays-per-second] rect", "data-rays-per-second")
    assert [float(r) for (r,) in rates] == pytest.approx([b["rays"] / (b["trace_ms"] / 1000) for b in bounces])
    # Every effect of the scene analysis with its reason.
    effects = page.locator("table.effects tbody tr")
    assert effects.count() == len(stats["scene"]["effects"])
    assert stats["scene"]["effects"][0]["reason"] in effects.first.inner_text()
    image = page.locator("figure.preview img")
    assert image.evaluate("img => img.naturalWidth") == int(JOB["width"])
    shot(page, "4-job")
    # The exposure control fetches the preview again, brighter.
    before = image.get_attribute("src")
    page.fill("#exposure", "2")
    page.dispatch_event("#exposure", "change")
    page.wait_for_function("src => document.querySelector('figure.preview img').src !== src", arg=before)
    assert page.locator("#exposure-value").inner_text() == "+2 stops"


def test_the_aov_layers_of_a_job_rendered_with_them(page: Any, api: httpx.Client) -> None:
    job = api.post("/v1/jobs", json={"sceneId": "cornell", "width": 48, "height": 36, "spp": 2, "aovs": True}).json()
    page.evaluate(f"location.hash = '#/job/{job['id']}'")
    page.locator("#layer").wait_for()  # the job view once the job has succeeded
    for layer in ("albedo", "normal", "depth", "color"):
        page.select_option("#layer", layer)
        page.locator(f"figure.preview img[data-layer={layer}]").wait_for()
        if layer == "normal":
            shot(page, "4-job-normal-layer")
    shown = page.eval_on_selector("figure.preview img", "img => img.naturalWidth")
    assert shown == 48


def test_the_comparison_of_afra_and_ours(page: Any, api: httpx.Client) -> None:
    ids = state["ids"]
    page.click("nav a[href='#/jobs']")
    for job_id in (ids["afra"], ids["ours"]):
        page.check(f"tr[data-job-id='{job_id}'] input[type=checkbox]")
    page.click("#compare-selected")
    difference = page.locator("canvas.difference")
    difference.wait_for()
    # afra and ours trace the same rays to the same hits: the images are equal, pixel for pixel.
    assert difference.get_attribute("data-max-difference") == "0"
    assert difference.get_attribute("data-differing-pixels") == "0"
    assert "identical" in page.locator("[data-difference] figcaption").inner_text()
    for method in ("afra", "ours"):
        stats = api.get(f"/v1/jobs/{ids[method]}/stats.json").json()
        trace = attrs(page, f"[data-chart=time-per-bounce] rect[data-part=trace][data-group={method}]", "data-ms")
        assert [float(ms) for (ms,) in trace] == [b["trace_ms"] for b in stats["bounces"]], method
    afra = api.get(f"/v1/jobs/{ids['afra']}/stats.json").json()
    ours = api.get(f"/v1/jobs/{ids['ours']}/stats.json").json()
    ratios = {m: float(r) for m, r in attrs(page, "#ratios tbody tr", "data-metric", "data-ratio")}
    assert ratios["rays"] == 1.0  # the same rays
    assert ratios["total time"] == pytest.approx(afra["totals"]["total_ms"] / ours["totals"]["total_ms"])
    assert ratios["ray/box tests"] == pytest.approx(ours["totals"]["ray_box_tests"] / afra["totals"]["ray_box_tests"])
    shot(page, "5-compare")


def test_accuracy_vs_time_for_a_series_against_a_reference(page: Any, api: httpx.Client) -> None:
    reference = state["ids"]["ours"]
    page.click("nav a[href='#/accuracy']")
    page.select_option("#series-reference", reference)
    page.fill("#series-spp", "1,4")
    page.click("text=Submit the series")
    page.locator("text=submitted 4 jobs").wait_for()
    page.locator("[data-chart=accuracy-rmse] circle[data-job]").nth(3).wait_for()
    dots = attrs(page, "[data-chart=accuracy-rmse] circle[data-job]", "data-job", "data-method", "data-value")
    assert len(dots) == 4
    for job_id, method, value in dots:
        job = api.get(f"/v1/jobs/{job_id}").json()
        assert job["spec"]["referenceJobId"] == reference and job["spec"]["method"] == method
        assert float(value) == job["statistics"]["vsReference"]["rmse"]
    assert {m for _, m, _ in dots} == {"afra", "ours"}
    shot(page, "6-accuracy")


def test_cancel_requeue_and_delete_from_the_table_and_the_filters(page: Any, api: httpx.Client) -> None:
    page.click("nav a[href='#/jobs']")
    page.locator("#submit-form").wait_for()
    # A job that runs for minutes: 2^28 paths of up to 32 bounces.
    for field, value in {"width": "128", "height": "128", "spp": "16384", "bounces": "32"}.items():
        page.fill(f"#field-{field}", value)
    page.select_option("#field-method", "ours")
    page.click("#submit-job")
    page.locator("#form-done:has-text('submitted ours')").wait_for()
    row = page.locator("#jobs-table tbody tr").first
    job_id = row.get_attribute("data-job-id")
    page.locator(f"tr[data-job-id='{job_id}'][data-state=JOB_STATE_RUNNING]").wait_for()
    page.click(f"tr[data-job-id='{job_id}'] button.cancel")
    page.locator(f"tr[data-job-id='{job_id}'][data-state=JOB_STATE_CANCELLED]").wait_for()
    assert api.get(f"/v1/jobs/{job_id}").json()["state"] == "JOB_STATE_CANCELLED"
    assert page.locator(f"tr[data-job-id='{job_id}'] button.cancel").count() == 0
    page.select_option("#filter-state", "JOB_STATE_CANCELLED")
    assert [r[0] for r in attrs(page, "#jobs-table tbody tr", "data-job-id")] == [job_id]
    page.select_option("#filter-state", "")
    page.select_option("#filter-method", "afra")
    methods = {r[0] for r in attrs(page, "#jobs-table tbody tr", "data-method")}
    assert methods == {"afra"}
    page.select_option("#filter-method", "")
    # Requeued, it runs again (its history kept); cancelled again, then deleted: gone from the table and the server.
    page.click(f"tr[data-job-id='{job_id}'] button.requeue")
    page.locator(f"tr[data-job-id='{job_id}'][data-state=JOB_STATE_RUNNING]").wait_for()
    page.click(f"tr[data-job-id='{job_id}'] button.cancel")
    page.locator(f"tr[data-job-id='{job_id}'][data-state=JOB_STATE_CANCELLED]").wait_for()
    page.click(f"tr[data-job-id='{job_id}'] button.delete")
    page.locator(f"tr[data-job-id='{job_id}']").wait_for(state="detached")
    assert api.get(f"/v1/jobs/{job_id}").status_code == 404


def test_every_control_is_labelled_and_a_phone_width_window_does_not_scroll_sideways(page: Any) -> None:
    page.click("nav a[href='#/jobs']")
    page.locator("#jobs-table tbody tr").first.wait_for()
    unlabelled = page.evaluate("""() => [...document.querySelectorAll('input, select, button, progress')]
        .filter(e => !(e.labels && e.labels.length) && !e.getAttribute('aria-label') && !e.textContent.trim())
        .map(e => e.outerHTML.slice(0, 80))""")
    assert unlabelled == []
    # Keyboard: from the drop zone (Enter opens the file chooser) Tab goes on to the form.
    page.focus("#drop-zone")
    page.keyboard.press("Tab")
    assert page.evaluate("document.activeElement.id") == "field-sceneId"
    page.set_viewport_size({"width": 400, "height": 800})
    for view in ("#/jobs", f"#/job/{state['ids']['ours']}", f"#/compare/{state['ids']['afra']},{state['ids']['ours']}"):
        page.evaluate(f"location.hash = '{view}'")
        page.wait_for_timeout(500)
        page.locator("main section").first.wait_for()
        assert page.evaluate("document.documentElement.scrollWidth") <= 400, view
    shot(page, "7-phone")
    page.set_viewport_size({"width": 1280, "height": 800})


def test_an_unreachable_server_is_said_so(browser: Any, server_binary: Path, tmp_path: Path) -> None:
    running = LocalServer(server_binary, data_dir=tmp_path / "data").start()
    context = browser.new_context()
    page = context.new_page()
    try:
        page.goto(running.url + "/")
        page.locator("#submit-form").wait_for(timeout=GUARD_MS)
        running.stop()
        page.click("#token-save")  # anything that asks the server again
        banner = page.locator("#banner")
        banner.wait_for(state="visible", timeout=GUARD_MS)
        assert "cannot be reached" in banner.inner_text()
    finally:
        context.close()
        running.stop()


def test_the_viewer_is_served_without_a_token_and_names_no_other_server(server: LocalServer) -> None:
    index = httpx.get(server.url + "/", timeout=30)
    assert index.status_code == 200 and index.headers["content-type"].startswith("text/html")
    script = httpx.get(server.url + "/viewer/app.js", timeout=30)
    assert script.status_code == 200
    assert "https://" not in index.text and "cdn" not in index.text
    assert httpx.get(server.url + "/v1/jobs", timeout=30).status_code == 401
    assert json.loads(httpx.get(server.url + "/v1/jobs", timeout=30).text)["error"]["code"] == "unauthenticated"
