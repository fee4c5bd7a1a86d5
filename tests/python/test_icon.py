"""Each .fmu carries its icon, model.png at the root of the archive (FMI 2.0, section 2.3),
drawn by src/fmi/icon.rs (each model's shapes in src/fmus/): a PNG that an independent decoder (Pillow, through matplotlib)
reads as a 128 x 128 RGBA picture with a drawing on a transparent ground."""

import io
import zipfile

import matplotlib.image
import pytest

from wheelset_hunting.paths import REPO


@pytest.mark.parametrize("model", ["WheelsetHunting", "BogieFrame", "CarBody",
                                   "VehicleHunting"])
def test_the_fmu_carries_its_icon(model):
    with zipfile.ZipFile(REPO / "build" / f"{model}.fmu") as z:
        assert "model.png" in z.namelist()
        picture = matplotlib.image.imread(io.BytesIO(z.read("model.png")), format="png")
    assert picture.shape == (128, 128, 4)
    opaque = (picture[:, :, 3] == 1.0).mean()
    assert 0.1 < opaque < 0.5, opaque
    assert picture[0, 0, 3] == 0.0, "a transparent ground"
