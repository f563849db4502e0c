<?xml version="1.0" encoding="UTF-8"?>
<!-- Lambertian 0.5: written by capict's bsdf/testdata/make_trees.py -->
<WindowElement xmlns="http://windows.lbl.gov" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <WindowElementType>System</WindowElementType>
  <FileType>BSDF</FileType>
  <Optical>
    <Layer>
      <Material>
        <Name>Lambertian 0.5</Name>
        <Manufacturer>capict tests</Manufacturer>
        <Thickness unit="Millimeter">4</Thickness>
      </Material>
      <DataDefinition>
        <IncidentDataStructure>TensorTree3</IncidentDataStructure>
      </DataDefinition>
      <WavelengthData>
        <LayerNumber>System</LayerNumber>
        <Wavelength unit="Integral">Visible</Wavelength>
        <SourceSpectrum>CIE Illuminant D65 1nm.ssp</SourceSpectrum>
        <DetectorSpectrum>ASTM E308 1931 Y.dsp</DetectorSpectrum>
      <WavelengthDataBlock>
        <WavelengthDataDirection>Reflection Front</WavelengthDataDirection>
        <AngleBasis>LBNL/Shirley-Chiu</AngleBasis>
        <ScatteringDataType>BTDF</ScatteringDataType>
        <ScatteringData>
{
{ 0.1591549 },
{ 0 },
{ 0.1591549 },
{ 0 },
{ 0.1591549 },
{ 0 },
{ 0.1591549 },
{ 0 }
}
        </ScatteringData>
      </WavelengthDataBlock>
      <WavelengthDataBlock>
        <WavelengthDataDirection>Reflection Back</WavelengthDataDirection>
        <AngleBasis>LBNL/Shirley-Chiu</AngleBasis>
        <ScatteringDataType>BTDF</ScatteringDataType>
        <ScatteringData>
{
{ 0.1591549 },
{ 0 },
{ 0.1591549 },
{ 0 },
{ 0.1591549 },
{ 0 },
{ 0.1591549 },
{ 0 }
}
        </ScatteringData>
      </WavelengthDataBlock>
      </WavelengthData>
    </Layer>
  </Optical>
</WindowElement>
