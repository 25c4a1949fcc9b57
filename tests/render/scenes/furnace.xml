<?xml version="1.0" encoding="utf-8"?>
<!-- The analytic furnace (pbrt-v4's integrator test): the camera inside a sphere whose inner
     surface is diffuse with albedo 1/2 and emits radiance 1/2. Every path sees
     L = Le + rho * L, so the exact radiance is 1/2 / (1 - 1/2) = 1 everywhere, at unlimited
     depth. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="resx" value="32"/>
    <default name="resy" value="32"/>
    <default name="max_depth" value="-1"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="60"/>
        <transform name="to_world">
            <lookat origin="0, 0, 0" target="0, 0, 1" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$resx"/>
            <integer name="height" value="$resy"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <float name="radius" value="10"/>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.5, 0.5, 0.5"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="0.5, 0.5, 0.5"/>
        </emitter>
    </shape>
</scene>
