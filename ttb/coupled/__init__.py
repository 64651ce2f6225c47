"""The coupled train--track--bridge engine, one module per block.

Vertical blocks (the ``coupled_vertical`` model, :mod:`ttb.solver`): ``options``,
``integrator`` (Zhai's method), ``layout`` (the named structures the kernels take),
``sparse`` (CSR helpers of the kernels), ``forces`` (the force routine: vehicles, contact,
rails, track structure, deck coupling), ``window`` (track window), ``system`` (assembly and
workspace), ``equilibrium`` (static start, highest frequency), ``driver`` (time loop) and
``channels`` (history channels, declared once).

The spatial model (:mod:`ttb.spatial`) adds its lateral, yaw and torsion blocks and creep
contact on top of these: ``lateral_layout``, ``lateral_system``, ``lateral_forces``,
``lateral_equilibrium``, ``lateral_driver``. No vertical block imports a lateral one (the
vertical model's fingerprint does not change with spatial-only code).
"""
