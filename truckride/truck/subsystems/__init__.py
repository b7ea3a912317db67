"""Subsystem builders of the MuJoCo truck: one template per module, numbers from the parameters.

The template-vs-parameters split of Chrono::Vehicle's subsystems (``ChLeafspringAxle`` asks for
numbers; the numbers live in data files): each module here owns one piece of topology and adds
it to an :class:`mujoco.MjSpec` from its typed parameters (:mod:`truckride.params`), returning a
small dataclass of what the subsystems after it need.  Nothing here imports
:mod:`truckride.truck.builder`; :func:`truckride.truck.builder.build_truck_spec` composes them.

Modules, in the order the composition calls them (the order fixes MuJoCo's object ids, which
the committed ``assets/truck_mjcf/truck.xml`` and the engines' index caches depend on)::

    frame     FrameParams + BuildOptions  → FrameBuild   segmented ladder, floating base,
                                                         mid-frame IMU, forward-speed servo
    payload   LumpedMass                  → PayloadBuild  welded items (engine, tanks, payload
                                                         spread over segments, rotary armature)
    (the static axle loads for the preloads: truckride.params.statics, from VehicleParams)
    axles     AxleParams + FrameBuild     → AxleBuild    axle beam and joints; per side the leaf
                                                         (tendon or SAE 3-link) and its damper
    tires     TireParams + AxleBuild      → TireBuild    per side the hub and road follower
    cab       CabParams + FrameBuild      → CabBuild     cab on four mount tendons (or the frame
                                                         mounting where there is no cab)
    seat      SeatParams + CabBuild       → SeatBuild    seat suspension and cushion
    driver    PatilDriver + SeatBuild     → DriverBuild  the seated 7-DOF driver
    stops     SuspensionParams + leaves   → tendon names progressive bump/rebound stops
                                                         (dead-band springs, no constraint rows)
    sensors   names of the above          → None         the sensors, grouped by kind

``common`` holds the two helpers every template uses (:data:`SIDES`, :func:`add_body`).
Axes and signs: :mod:`truckride.truck.builder` (ISO 8855: x forward, y left, z up).
"""
