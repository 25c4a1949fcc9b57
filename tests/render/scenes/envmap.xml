<?xml version="1.0" encoding="utf-8"?>
<!-- A diffuse sphere and a glossy one on a diffuse floor under an environment map with a sun
     (sky.exr, made by make_sky.py): direct sampling of the map through its table, and MIS
     against BSDF sampling on the glossy sphere. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="resx" value="96"/>
    <default name="resy" value="64"/>
    <default name="max_depth" value="3"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 6" target="0, 0.6, 0" up="0, 1, 0"/>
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

    <emitter type="envmap">
        <string name="filename" value="sky.exr"/>
        <transform name="to_world">
            <rotate y="1" angle="30"/>
        </transform>
    </emitter>

    <bsdf type="diffuse" id="floor">
        <rgb name="reflectance" value="0.5, 0.45, 0.4"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="5" y="5" z="1"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.9" y="0.7" z="0"/>
        <float name="radius" value="0.7"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.7, 0.3, 0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.7" z="0"/>
        <float name="radius" value="0.7"/>
        <bsdf type="roughplastic">
            <float name="alpha" value="0.1"/>
            <rgb name="diffuse_reflectance" value="0.2, 0.3, 0.6"/>
        </bsdf>
    </shape>
</scene>
