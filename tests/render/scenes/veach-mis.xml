<?xml version="1.0" encoding="utf-8"?>
<!-- After Veach's multiple importance sampling test (his thesis, figure 9.2): four plates of
     decreasing roughness reflect four sphere lights of increasing size and equal power. BSDF
     sampling alone fails on the small lights over rough plates, light sampling alone on the
     large lights over smooth plates; only their combination renders every reflection well.
     Aether's own geometry; no third-party data. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="resx" value="128"/>
    <default name="resy" value="96"/>
    <default name="max_depth" value="4"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="38"/>
        <transform name="to_world">
            <lookat origin="0, 2, 16" target="0, 0.5, 0" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="grey">
        <rgb name="reflectance" value="0.4, 0.4, 0.4"/>
    </bsdf>

    <!-- The plates: 8 x 1 rectangles, each tilted to mirror the lights towards the camera. -->
    <bsdf type="roughconductor" id="plate1">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.01"/>
    </bsdf>
    <bsdf type="roughconductor" id="plate2">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.04"/>
    </bsdf>
    <bsdf type="roughconductor" id="plate3">
        <string name="distribution" value="beckmann"/>
        <float name="alpha" value="0.1"/>
    </bsdf>
    <bsdf type="roughconductor" id="plate4">
        <string name="distribution" value="beckmann"/>
        <float name="alpha" value="0.25"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="4" y="0.55" z="1"/>
            <rotate x="1" angle="-77.9"/>
            <translate x="0" y="-1.8" z="3.6"/>
        </transform>
        <ref id="plate1"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="4" y="0.55" z="1"/>
            <rotate x="1" angle="-74.8"/>
            <translate x="0" y="-1" z="2.4"/>
        </transform>
        <ref id="plate2"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="4" y="0.55" z="1"/>
            <rotate x="1" angle="-71.7"/>
            <translate x="0" y="-0.2" z="1.2"/>
        </transform>
        <ref id="plate3"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="4" y="0.55" z="1"/>
            <rotate x="1" angle="-68.2"/>
            <translate x="0" y="0.6" z="0"/>
        </transform>
        <ref id="plate4"/>
    </shape>

    <!-- Floor and back wall. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="12" y="12" z="1"/>
            <rotate x="1" angle="-90"/>
            <translate x="0" y="-3" z="0"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="12" y="8" z="1"/>
            <translate x="0" y="3.8" z="-6"/>
        </transform>
        <ref id="grey"/>
    </shape>

    <!-- Four sphere lights of equal power (radiance times area), and a dim fill light. -->
    <shape type="sphere">
        <point name="center" x="-3.75" y="4" z="-3"/>
        <float name="radius" value="0.03"/>
        <emitter type="area"><rgb name="radiance" value="800, 800, 800"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.25" y="4" z="-3"/>
        <float name="radius" value="0.1"/>
        <emitter type="area"><rgb name="radiance" value="72, 72, 72"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.25" y="4" z="-3"/>
        <float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.75" y="4" z="-3"/>
        <float name="radius" value="0.9"/>
        <emitter type="area"><rgb name="radiance" value="0.9, 0.9, 0.9"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="8" z="8"/>
        <float name="radius" value="0.5"/>
        <emitter type="area"><rgb name="radiance" value="30, 30, 30"/></emitter>
    </shape>
</scene>
