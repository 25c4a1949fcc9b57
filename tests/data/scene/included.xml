<scene version="3.0.0">
    <bsdf type="diffuse" id="included_white">
        <rgb name="reflectance" value="0.8, 0.8, 0.8"/>
    </bsdf>
</scene>
