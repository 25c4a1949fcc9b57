<?xml version="1.0" encoding="utf-8"?>
<!-- For plugins/constant.cpp: a camera looking at nothing; the plugin's radiance is (r, x, y)
     whatever the scene, r from the integrator's parameters below. -->
<scene version="3.0.0">
    <default name="radiance" value="0.75"/>

    <integrator type="constant">
        <float name="radiance" value="$radiance"/>
    </integrator>

    <sensor type="perspective">
        <sampler type="independent">
            <integer name="sample_count" value="2"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="12"/>
            <integer name="height" value="8"/>
        </film>
    </sensor>
</scene>
