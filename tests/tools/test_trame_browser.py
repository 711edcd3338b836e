"""The first notebook under trame's server-side backends, seen in a real headless browser.

The notebook runs in a real kernel (nbclient), with its ``pv.set_jupyter_backend("static")``
switched to ``"server"`` or ``"trame"``. While that kernel is alive, Chromium (Debian's
``chromium`` and ``chromium-driver``, driven by Selenium) opens the trame viewer each
``pl.show()`` made, as the notebook's iframe would, and the test reads the browser's own
screenshot. ``.ci/run`` installs Chromium.
"""

from __future__ import annotations

import io
import json
import math
import re
import shutil
import time
from pathlib import Path

import imageio.v2 as imageio
import nbformat
import numpy as np
import pytest
from nbclient import NotebookClient

EXAMPLES = Path(__file__).parents[2] / "examples"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
VIEWER_URL = re.compile(r"http://localhost:\d+/index\.html\?ui=[^\\\"&]+")

pytestmark = pytest.mark.skipif(
    CHROMIUM is None or DRIVER is None,
    reason="Chromium is not installed (apt-get install chromium chromium-driver; "
    ".ci/run installs them)",
)


@pytest.fixture(autouse=True)
def _environment(monkeypatch):
    monkeypatch.setenv("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")


@pytest.fixture
def browser():
    webdriver = pytest.importorskip("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for argument in (
        "--headless=new",
        "--no-sandbox",
        "--disable-dev-shm-usage",
        "--window-size=800,600",
    ):
        options.add_argument(argument)
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    yield driver
    driver.quit()


def offline(output: dict) -> bool:
    """trame_vtklocal (installed with trame-pyvista) tries to download VTK.wasm for its
    client-side view when it loads; offline that fails in the background and is printed.
    Server-side rendering never uses it."""
    return "gitlab.kitware.com" in output.get("text", "")


def screenshot(driver) -> np.ndarray:
    return imageio.imread(io.BytesIO(driver.get_screenshot_as_png()))[..., :3]


def mirror_disc(image: np.ndarray) -> np.ndarray:
    """Pixels well inside the mirror sphere: radius 1 at 5 units, 30-degree view, centred.

    The viewer fills the page, so the sphere's size follows the page's height.
    """
    height, width = image.shape[:2]
    radius = 0.8 * (height / 2) * math.tan(math.asin(1 / 5)) / math.tan(math.radians(15))
    rows, cols = np.indices((height, width))
    return (rows - height / 2) ** 2 + (cols - width / 2) ** 2 < radius**2


def red(image: np.ndarray) -> np.ndarray:
    return (image[..., 0] > 200) & (image[..., 1] < 140) & (image[..., 2] < 140)


def wait_for_render(driver, *, timeout: float = 30.0) -> np.ndarray:
    """The page's screenshot once the server's first image has arrived (the floor shows)."""
    deadline = time.monotonic() + timeout
    while True:
        image = screenshot(driver)
        floor = np.all(np.abs(image.astype(int) - (0x50, 0x50, 0x60)) < 12, axis=-1)
        if floor.mean() > 0.05 or time.monotonic() > deadline:
            return image
        time.sleep(0.25)


@pytest.mark.parametrize("backend", ["server", "trame"])
def test_the_browser_shows_a_live_reflection(backend, browser, tmp_path):
    pytest.importorskip("trame_pyvista")
    notebook = nbformat.read(EXAMPLES / "first_reflection.ipynb", as_version=4)
    source = notebook.cells[1].source
    assert 'pv.set_jupyter_backend("static")' in source
    notebook.cells[1].source = source.replace('"static"', f'"{backend}"')
    client = NotebookClient(
        notebook,
        timeout=300,
        kernel_name="python3",
        store_widget_state=True,
        resources={"metadata": {"path": tmp_path}},
    )
    with client.setup_kernel():
        for index, cell in enumerate(notebook.cells):
            client.execute_cell(cell, index)
        errors = [
            o
            for c in notebook.cells
            for o in c.get("outputs", [])
            if o["output_type"] == "error" or (o.get("name") == "stderr" and not offline(o))
        ]
        assert not errors, errors
        urls = list(dict.fromkeys(VIEWER_URL.findall(json.dumps(client.widget_state))))
        assert len(urls) == 2, urls  # one trame viewer per pl.show()

        pictures = []
        for url in urls:
            browser.get(url)
            pictures.append(wait_for_render(browser))
        before, after = pictures
        disc = mirror_disc(before)
        # The cube (red) is seen in the mirror, and not only beside it ...
        assert red(before)[disc].sum() > 200
        # ... and where it is: the second notebook cell moved it behind the mirror's shoulder.
        moved = np.abs(before.astype(int) - after.astype(int)).max(axis=-1) > 40
        assert moved[disc].mean() > 0.01

        # Orbit in the browser, through the viewer's own mouse events: the server recaptures.
        from selenium.webdriver.common.action_chains import ActionChains

        width = after.shape[1]
        body = browser.find_element("tag name", "body")
        ActionChains(browser).move_to_element_with_offset(
            body, width // 4, 0
        ).click_and_hold().move_by_offset(-width // 3, 0).release().perform()
        deadline = time.monotonic() + 30
        while True:
            orbited = screenshot(browser)
            changed = np.abs(orbited.astype(int) - after.astype(int)).max(axis=-1) > 40
            if changed[disc].mean() > 0.01 or time.monotonic() > deadline:
                break
            time.sleep(0.25)
        # Inside the mirror only the reflection can change: the reflected cube swung across it.
        assert changed[disc].mean() > 0.01
        # The mirror still shows the scene (the floor's grey, the cube's red, the cone's gold).
        assert orbited[disc].std() > 20
