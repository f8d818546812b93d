"""DICOM CT slices for the CLI tests, written byte by byte (explicit VR
little endian, Part-10 header) with nothing but the standard library."""
import struct


def element(group, number, vr, value):
    """One data element; a str value is padded to an even length."""
    if isinstance(value, str):
        value = value.encode()
        value += (b"\0" if vr == "UI" else b" ") if len(value) % 2 else b""
    if vr in ("OB", "OW"):
        return struct.pack("<HH2sHI", group, number, vr.encode(), 0, len(value)) + value
    return struct.pack("<HH2sH", group, number, vr.encode(), len(value)) + value


def ct_slice(sop, study, series, frame, series_number, instance, position, size, spacing, thickness, pixels):
    """A CT image file: axial, `size` x `size` stored values (int16 bytes, HU + 1024), ImagePositionPatient `position`."""
    meta = element(2, 1, "OB", b"\0\1") + element(2, 2, "UI", "1.2.840.10008.5.1.4.1.1.2") + \
        element(2, 3, "UI", sop) + element(2, 0x10, "UI", "1.2.840.10008.1.2.1")
    data = [element(8, 0x16, "UI", "1.2.840.10008.5.1.4.1.1.2"), element(8, 0x18, "UI", sop),
            element(8, 0x60, "CS", "CT"), element(0x18, 0x50, "DS", "%g" % thickness),
            element(0x20, 0x0D, "UI", study), element(0x20, 0x0E, "UI", series),
            element(0x20, 0x11, "IS", str(series_number)), element(0x20, 0x13, "IS", str(instance)),
            element(0x20, 0x32, "DS", "%g\\%g\\%g" % tuple(position)), element(0x20, 0x37, "DS", "1\\0\\0\\0\\1\\0"),
            element(0x20, 0x52, "UI", frame), element(0x28, 2, "US", struct.pack("<H", 1)),
            element(0x28, 4, "CS", "MONOCHROME2"), element(0x28, 0x10, "US", struct.pack("<H", size)),
            element(0x28, 0x11, "US", struct.pack("<H", size)), element(0x28, 0x30, "DS", "%g\\%g" % (spacing, spacing)),
            element(0x28, 0x100, "US", struct.pack("<H", 16)), element(0x28, 0x101, "US", struct.pack("<H", 16)),
            element(0x28, 0x102, "US", struct.pack("<H", 15)), element(0x28, 0x103, "US", struct.pack("<H", 1)),
            element(0x28, 0x1052, "DS", "-1024"), element(0x28, 0x1053, "DS", "1"),
            element(0x7FE0, 0x10, "OW", pixels)]
    return b"\0" * 128 + b"DICM" + element(2, 0, "UL", struct.pack("<I", len(meta))) + meta + b"".join(data)
