schema_version: 1
component: PortPlateOrifice
doc: >
  The passage between one cylinder and one kidney of the port (valve) plate,
  with its V-groove, PUMP_MODEL.md section 11.3, and the compressible orifice
  law of section 2 (seed Eq. 3-4), m_flow from a (the cylinder) to b (the
  kidney). The open area Omega(phi) of the cylinder port over the kidney and
  its groove, at the timing angle phi = shaft_speed time + timing_phase from
  BDC, is the law of pumps/PartialPortPlateOrifice (documented there).
  Defaults: the delivery kidney 20-165 deg with its 8-20 deg pre-compression
  groove; the suction kidney is 203-340 deg with its 193-203 deg
  decompression groove. pumps/DeliveryPortPlateOrifice is the same passage
  with the jet and port-pressure force on the delivery fluid column
  (section 4).
extends: pumps/PartialPortPlateOrifice
