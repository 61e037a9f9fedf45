"""The two readings of the lab rig's insert section (RigGeometry.insert)."""

import pytest

from dsvib.dissertation import rig
from dsvib.sections import Section


def test_annular_reading_is_the_ring_alone():
    solid, ring = rig.RigGeometry(), rig.RigGeometry(insert="annular")
    assert solid.insert_section == Section.solid_circle(solid.insert_diameter)
    assert ring.insert_section == Section.hollow_circle(ring.insert_diameter, ring.rod_diameter)
    # the insert's own mass does not depend on how the section is read (about 0.103 kg)
    assert ring.insert_mass == pytest.approx(solid.insert_mass, rel=1e-12)
    assert 0.10 < solid.insert_mass < 0.106


def test_unknown_insert_reading_is_refused():
    with pytest.raises(ValueError, match="insert must be one of 'solid', 'annular'"):
        rig.RigGeometry(insert="hollow")
