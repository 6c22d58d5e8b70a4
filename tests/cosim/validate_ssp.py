#!/usr/bin/env python3
"""Validates SSP packages against the SSP 1.0 XML schemas (the copies fmpy ships in
fmpy/ssp/schema) with lxml, and reads them with fmpy's SSD reader.

    validate_ssp.py SYSTEM.ssp [SYSTEM2.ssp ...]

Checks SystemStructure.ssd against SystemStructureDescription.xsd and every
resources/*.ssv against SystemStructureParameterValues.xsd, and that every component's
source and every parameter binding's source is in the archive. Exits non-zero naming the
file and the schema's first errors.
"""

import os
import sys
import zipfile

import fmpy.ssp.ssd as ssd
from lxml import etree

SCHEMA = os.path.join(os.path.dirname(ssd.__file__), "schema")
NS = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def validate(ssp):
    schemas = {x: etree.XMLSchema(etree.parse(os.path.join(SCHEMA, x)))
               for x in ("SystemStructureDescription.xsd", "SystemStructureParameterValues.xsd")}
    failed = []
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
        files = [("SystemStructure.ssd", "SystemStructureDescription.xsd")]
        files += [(n, "SystemStructureParameterValues.xsd") for n in sorted(names) if n.endswith(".ssv")]
        for name, xsd in files:
            if name not in names:
                failed.append(f"{ssp}: no {name}")
                continue
            doc = etree.fromstring(z.read(name))
            schema = schemas[xsd]
            if not schema.validate(doc):
                errors = "; ".join(str(e) for e in list(schema.error_log)[:3])
                failed.append(f"{ssp}: {name} is not valid against {xsd}: {errors}")
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        for comp in root.iter(f"{NS}Component"):
            refs = [comp.get("source")] + [b.get("source") for b in comp.iter(f"{NS}ParameterBinding")]
            failed += [f"{ssp}: {comp.get('name')} refers to {r}, not in the archive"
                       for r in refs if r not in names]
    if failed:
        return failed
    system = ssd.read_ssd(ssp, validate=True).system
    print(f"{ssp}: valid SSP 1.0 ({len(files)} files), system {system.name}: "
          f"{', '.join(e.name for e in system.elements)}; {len(system.connections)} connections")
    return failed


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    failed = [f for ssp in sys.argv[1:] for f in validate(ssp)]
    if failed:
        sys.exit("\n".join(failed))


if __name__ == "__main__":
    main()
