<?xml version="1.0" encoding="utf-8"?>
<!-- Four spheres of rough glass (GGX and Beckmann, isotropic and anisotropic, three indices of
     refraction, one with a tinted transmittance) on a diffuse floor in front of a wall, lit by
     a rectangular area light and a point light: paths that reflect off and refract through
     rough interfaces, in and out, where BSDF and emitter sampling both reach the lights through
     glossy lobes and MIS weighs them. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="resx" value="96"/>
    <default name="resy" value="64"/>
    <default name="max_depth" value="8"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 2, 7" target="0, 0.7, 0" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="wall">
        <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="6" y="6" z="1"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="wall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="6" y="4" z="1"/>
            <translate x="0" y="4" z="-2"/>
        </transform>
        <ref id="wall"/>
    </shape>

    <shape type="sphere">
        <point name="center" x="-2.1" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.1"/>
            <float name="int_ior" value="1.5"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughdielectric">
            <string name="distribution" value="beckmann"/>
            <float name="alpha" value="0.3"/>
            <float name="int_ior" value="1.5"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.3"/>
            <float name="int_ior" value="1.33"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.6"/>
            <float name="int_ior" value="1.8"/>
            <rgb name="specular_transmittance" value="0.9, 0.6, 0.3"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.6" z="1"/>
            <rotate x="1" angle="90"/>
            <translate x="0" y="3.5" z="1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="12, 11, 10"/>
        </emitter>
    </shape>
    <emitter type="point">
        <point name="position" x="2.5" y="2.5" z="2.5"/>
        <rgb name="intensity" value="6, 6, 8"/>
    </emitter>
</scene>
