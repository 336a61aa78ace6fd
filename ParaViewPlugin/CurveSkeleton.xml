<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeHexCurveSkeleton" class="vtkCurveSkeleton" label="Curve Skeleton">
      <Documentation
        short_help="Mean-curvature-flow curve skeleton of a closed surface, with radii and local frames."
        long_help="Contracts a closed triangle surface by mean curvature flow into a curve skeleton.">
        Computes the mean curvature flow curve skeleton (Tagliasacchi et al. 2012, CGAL 5.5) of a closed,
        manifold, single-component triangle surface. Output "Skeleton" holds the skeleton graph as points and
        lines with point arrays Radius, Degree and an orthonormal local frame (Tangent, FrameU, FrameV) carried
        along each chain by parallel transport. Output "Surface" is the input with SkeletonPointId on its points
        and cells. Polygons are triangulated, duplicate points merged and inward surfaces flipped outward; any
        other defect (holes, non-manifold parts, several components...) is reported as an error naming it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed triangle surface (vtkPolyData).</Documentation>
      </InputProperty>

      <DoubleVectorProperty name="QualitySpeedTradeoff" command="SetQualitySpeedTradeoff"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.000001"/>
        <Documentation>
          Weight of the velocity term of the flow (CGAL's quality_speed_tradeoff). Larger values contract
          faster and give a less smooth skeleton.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MediallyCentered" command="SetMediallyCentered"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Pull the skeleton towards the medial axis (slower, better centred).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MediallyCenteredSpeedTradeoff" command="SetMediallyCenteredSpeedTradeoff"
        number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the pull towards the medial axis (CGAL's medially_centered_speed_tradeoff); used when
          MediallyCentered is on.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="MediallyCentered" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AreaVariationFactor" command="SetAreaVariationFactor"
        number_of_elements="1" default_values="0.0001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The contraction stops when the surface area changes by less than this fraction of the original area
          in one iteration.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxIterations" command="SetMaxIterations"
        number_of_elements="1" default_values="500">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Upper bound on the number of contraction iterations.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxTriangleAngle" command="SetMaxTriangleAngle"
        number_of_elements="1" default_values="110">
        <DoubleRangeDomain name="range" min="60" max="180"/>
        <Documentation>
          During remeshing, triangles with an angle larger than this (degrees) are split.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinEdgeLength" command="SetMinEdgeLength"
        number_of_elements="1" default_values="0.002">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          During remeshing, edges shorter than this fraction of the bounding-box diagonal are collapsed.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PruneFactor" command="SetPruneFactor"
        number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Terminal branches shorter than this many times the radius at their junction are removed, shortest
          first (twigs that the contraction leaves at rounded ends and on irregular meshes). 0 keeps CGAL's
          graph unchanged.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefineCorrespondence" command="SetRefineCorrespondence"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Move each surface vertex's skeleton point along the skeleton to the nearest point of the branch CGAL
          assigned it to. CGAL's vertices drift along the skeleton while contracting, so its raw correspondence
          can be far from the vertex.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TangentSmoothing" command="SetTangentSmoothing"
        number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>
          Number of skeleton edges on each side of a point whose directions are averaged into its tangent.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Contraction (CGAL mean curvature flow)">
        <Property name="QualitySpeedTradeoff"/>
        <Property name="MediallyCentered"/>
        <Property name="MediallyCenteredSpeedTradeoff"/>
        <Property name="AreaVariationFactor"/>
        <Property name="MaxIterations"/>
      </PropertyGroup>
      <PropertyGroup label="Remeshing during contraction">
        <Property name="MaxTriangleAngle"/>
        <Property name="MinEdgeLength"/>
      </PropertyGroup>
      <PropertyGroup label="Correspondence and pruning">
        <Property name="PruneFactor"/>
        <Property name="RefineCorrespondence"/>
      </PropertyGroup>
      <PropertyGroup label="Local frames">
        <Property name="TangentSmoothing"/>
      </PropertyGroup>

      <OutputPort name="Skeleton" index="0" id="port0"/>
      <OutputPort name="Surface" index="1" id="port1"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
