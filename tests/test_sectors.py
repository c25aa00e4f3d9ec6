"""The patent's fall-direction sectors: boundaries and validation."""
import pytest

from zenoqi.services.motion.fall_manager.sectors import DEFAULT_SECTORS, sector, validate_sectors


@pytest.mark.parametrize("angle,name", [
    (0, "Forward"), (-60, "Forward"), (59.999, "Forward"), (60, "Right"), (119.9, "Right"),
    (120, "Back"), (180, "Back"), (-180, "Back"), (-120.001, "Back"), (-120, "Left"), (-60.001, "Left"),
    (300, "Forward"), (-300, "Right"),
])
def test_every_sector_boundary(angle, name):
    assert sector(angle) == name


def test_sector_configs_are_validated():
    validate_sectors(DEFAULT_SECTORS)
    with pytest.raises(ValueError, match="in none"):
        validate_sectors({"Forward": (-60, 60), "Right": (60, 120), "Back": (130, -120), "Left": (-120, -60)})
    with pytest.raises(ValueError, match="each direction once"):
        validate_sectors({"Forward": (-90, 90), "Right": (60, 120), "Back": (120, -120), "Left": (-120, -90)})
