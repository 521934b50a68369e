"""
pivotplan C++ core (private; import pivotplan instead)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AcmStats', 'AllowedCollisionMatrix', 'CalibrationKind', 'CanReassembler', 'CanReassemblyStats', 'CartesianGains', 'CollisionGeometry', 'CollisionWorld', 'ControlStatus', 'DistancePair', 'EmulatedTactileSensor', 'FingerCombination', 'GraspCommand', 'GraspCommandEvent', 'GraspMode', 'GraspSim', 'GraspSimParams', 'GripperClient', 'GripperClientOptions', 'GripperClientStats', 'GripperEmulator', 'GripperEmulatorOptions', 'GripperFaults', 'GripperModelParams', 'GripperPlant', 'GripperTransport', 'InputError', 'IoStatus', 'JointLimitsOptions', 'LimitSurface', 'MeshCollision', 'MeshReport', 'ModalitySwitchOptions', 'ModelOptions', 'MotionPlanner', 'MotionResult', 'MotionSummary', 'ObjectModel', 'Obstacle', 'PadParams', 'Phase', 'PickAndPlacePlan', 'PickAndPlaceRequest', 'PivotAngleEstimator', 'PivotCorrection', 'PivotCorrectionOutput', 'PivotCorrectionParams', 'PivotCorrectionStatus', 'PivotEstimatorParams', 'PlanStatus', 'PlannerOptions', 'PlanningScene', 'RobotModel', 'SceneDiff', 'Shape', 'ShapeType', 'SlipController', 'SlipControllerParams', 'SlipObserverParams', 'StepTimings', 'SupportFace', 'SupportResult', 'SwitchRuntime', 'SwitchRuntimeOptions', 'SwitchRuntimeOutput', 'SwitchRuntimeStatus', 'TactileCalibration', 'TactileDevice', 'TactileFault', 'TactileMode', 'TactilePadModel', 'TactilePadParams', 'TactileParserStats', 'TactileReading', 'TactileSensorConfig', 'TactileSensorParams', 'TactileState', 'ToolMotion', 'Trajectory', 'WsgCommand', 'WsgDecoder', 'WsgDecoderStats', 'WsgGraspState', 'WsgStatus', 'WsgStreamState', 'approach_angle', 'bottom_z', 'can_fragment', 'command_name', 'derive_switch_events', 'encode_wsg_frame', 'grasp_frame', 'parse_command', 'validate_planner_options', 'validate_request', 'validate_request_in_scene', 'version', 'wsg_crc']
class InputError(ValueError):
    """
    Bad input (a file, field, link, index or value); the message names it. A ValueError.
    """
class ShapeType:
    """
    Kind of collision shape.
    
    Members:
    
      Box
    
      Cylinder
    
      Sphere
    
      Capsule
    
      Mesh
    """
    Box: typing.ClassVar[ShapeType]
    Capsule: typing.ClassVar[ShapeType]
    Cylinder: typing.ClassVar[ShapeType]
    Mesh: typing.ClassVar[ShapeType]
    Sphere: typing.ClassVar[ShapeType]
    __members__: typing.ClassVar[dict[str, ShapeType]]
    @typing.overload
    def __eq__(self, other: ShapeType) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ShapeType) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Shape:
    """
    A collision shape in its own frame S (box centred, cylinder and capsule along z_S). Lengths in metres.
    """
    @staticmethod
    def box(sx: typing.SupportsFloat | typing.SupportsIndex, sy: typing.SupportsFloat | typing.SupportsIndex, sz: typing.SupportsFloat | typing.SupportsIndex) -> Shape:
        """
        Box with edge lengths sx, sy, sz [m].
        """
    @staticmethod
    def capsule(radius: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex) -> Shape:
        """
        Capsule: radius [m], length of the segment along z [m].
        """
    @staticmethod
    def cylinder(radius: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex) -> Shape:
        """
        Cylinder of radius [m] and length [m] along z.
        """
    @staticmethod
    def mesh(path: str, scale: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> Shape:
        """
        Mesh file (STL, OBJ, DAE).
        """
    @staticmethod
    def sphere(radius: typing.SupportsFloat | typing.SupportsIndex) -> Shape:
        """
        Sphere of radius [m].
        """
    def __repr__(self) -> str:
        ...
    @property
    def length(self) -> float:
        """
        Length along z [m].
        """
    @property
    def mesh_path(self) -> str:
        """
        Mesh file path.
        """
    @property
    def radius(self) -> float:
        """
        Radius [m].
        """
    @property
    def scale(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Mesh scale per axis.
        """
    @property
    def size(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Box edge lengths [m].
        """
    @property
    def type(self) -> ShapeType:
        """
        ShapeType.
        """
class MeshCollision:
    """
    What a URDF mesh collision element becomes: Hull (its convex hull, cached on disk; the default), Exact (the mesh as is), Decompose (convex decomposition; not available in this build).
    
    Members:
    
      Hull
    
      Exact
    
      Decompose
    """
    Decompose: typing.ClassVar[MeshCollision]
    Exact: typing.ClassVar[MeshCollision]
    Hull: typing.ClassVar[MeshCollision]
    __members__: typing.ClassVar[dict[str, MeshCollision]]
    @typing.overload
    def __eq__(self, other: MeshCollision) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: MeshCollision) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class MeshReport:
    """
    What became of one URDF mesh collision element.
    """
    def __repr__(self) -> str:
        ...
    @property
    def cache_hit(self) -> bool:
        """
        The hull came from the cache.
        """
    @property
    def closed(self) -> bool:
        """
        The source mesh is closed.
        """
    @property
    def convex(self) -> bool:
        """
        The source mesh was already convex.
        """
    @property
    def geometry(self) -> str:
        """
        Geometry name '<link>/<k>'.
        """
    @property
    def hull_volume(self) -> float:
        """
        Volume of the geometry used [m^3] (= mesh_volume when exact).
        """
    @property
    def link(self) -> str:
        """
        Link name.
        """
    @property
    def mesh_volume(self) -> float:
        """
        Volume of the source mesh, scaled [m^3].
        """
    @property
    def mode(self) -> MeshCollision:
        """
        MeshCollision used.
        """
    @property
    def pieces(self) -> int:
        """
        Convex pieces used.
        """
    @property
    def source_path(self) -> str:
        """
        The mesh file the URDF names.
        """
    @property
    def used_path(self) -> str:
        """
        The file the collision geometry reads (the hull in the cache).
        """
class ModelOptions:
    """
    Robot metadata not in the URDF (see RobotModel.from_urdf).
    """
    def __init__(self) -> None:
        """
        Defaults: fixed base, no fingers, pivot axis x, hulls for meshes.
        """
    @property
    def base_joints(self) -> list[str]:
        """
        The mobile base's joints on the chain (x, y, yaw; any names).
        """
    @base_joints.setter
    def base_joints(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def cache_dir(self) -> str:
        """
        Cache folder ('' : $PIVOTPLAN_CACHE_DIR, $XDG_CACHE_HOME/pivotplan, ~/.cache/pivotplan).
        """
    @cache_dir.setter
    def cache_dir(self, arg0: str) -> None:
        ...
    @property
    def finger_joints(self) -> list[str]:
        """
        Prismatic finger joints off the chain (frozen at half the opening).
        """
    @finger_joints.setter
    def finger_joints(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def gripper_opening(self) -> float:
        """
        Distance between the finger pads [m].
        """
    @gripper_opening.setter
    def gripper_opening(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def link_mesh_collision(self) -> dict[str, MeshCollision]:
        """
        Per link name: MeshCollision overriding mesh_collision.
        """
    @link_mesh_collision.setter
    def link_mesh_collision(self, arg0: collections.abc.Mapping[str, MeshCollision]) -> None:
        ...
    @property
    def max_depth(self) -> int:
        """
        Deepest link tree allowed.
        """
    @max_depth.setter
    def max_depth(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_gripper_opening(self) -> float:
        """
        [m]
        """
    @max_gripper_opening.setter
    def max_gripper_opening(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_links(self) -> int:
        """
        Most links a URDF may have.
        """
    @max_links.setter
    def max_links(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mesh_collision(self) -> MeshCollision:
        """
        MeshCollision of every mesh link (default Hull).
        """
    @mesh_collision.setter
    def mesh_collision(self, arg0: MeshCollision) -> None:
        ...
    @property
    def object_margin(self) -> float:
        """
        Held object's collision margin [m] for the planner (NaN: its default).
        """
    @object_margin.setter
    def object_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def package_dirs(self) -> list[str]:
        """
        Directories for package:// paths (package roots or folders of packages).
        """
    @package_dirs.setter
    def package_dirs(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def pivot_axis_T(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Pivot (closing) axis in the tool frame T (any unit axis perpendicular to z_T).
        """
    @pivot_axis_T.setter
    def pivot_axis_T(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def pivot_joint(self) -> str:
        """
        Name of the pivot joint.
        """
    @pivot_joint.setter
    def pivot_joint(self, arg0: str) -> None:
        ...
    @property
    def pivot_velocity_limit(self) -> float:
        """
        [rad/s]
        """
    @pivot_velocity_limit.setter
    def pivot_velocity_limit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def security_margin(self) -> float:
        """
        Links' collision margin [m] for the planner (NaN: its default).
        """
    @security_margin.setter
    def security_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CollisionGeometry:
    """
    A shape fixed on a body: X_BS is its pose in the body frame.
    """
    @property
    def X_BS(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Pose of the shape in the body frame (4x4).
        """
    @property
    def body(self) -> int:
        """
        Body index.
        """
    @property
    def mesh_report(self) -> MeshReport | None:
        """
        MeshReport of a URDF mesh element, None otherwise.
        """
    @property
    def name(self) -> str:
        """
        '<link>/<k>' or the object's name.
        """
    @property
    def shape(self) -> Shape:
        """
        The Shape.
        """
class ObjectModel:
    """
    The one object type: the knowledge base's objects, what a plan carries, what the model hangs from the pivot joint, what the grasp simulator and pivotplan-rt hold. Frame O: origin at the grasp point, x_O the closing (pivot) axis, z_O the approach direction into the object; the shape's frame S at X_OS in O. SI units.
    """
    @staticmethod
    def stock_box() -> ObjectModel:
        """
        The simulator's stock object: a 0.5 kg box 0.06 x 0.06 x 0.15 m grasped 0.025 m below its top, CoG 0.05 m along z_O, inertia 5e-4 kg m^2, mu 0.5.
        """
    def __copy__(self) -> ObjectModel:
        """
        A copy.
        """
    def __deepcopy__(self, memo: dict) -> ObjectModel:
        """
        A copy.
        """
    @typing.overload
    def __init__(self, name: str, mass: typing.SupportsFloat | typing.SupportsIndex, p_OCog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], shape: Shape, X_OS: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"] | None = None, width: typing.SupportsFloat | typing.SupportsIndex = 0.0, mu: typing.SupportsFloat | typing.SupportsIndex = 0.0, inertia: typing.SupportsFloat | typing.SupportsIndex = ..., description: str = '') -> None:
        """
        name, mass, p_OCog, shape required (the rest by keyword): name, mass [kg], p_OCog (CoG offset from the grasp point in O) [m], shape with pose X_OS in O (4x4, default identity), width between the pads when grasped [m] (0: keep the opening), mu (nominal pad/object friction) [-], inertia about the axis through the CoG along x_O [kg m^2] (nan: the uniform solid's), description. Checked as validate() does (ValueError naming the field).
        """
    @typing.overload
    def __init__(self, other: ObjectModel) -> None:
        """
        A copy.
        """
    def __repr__(self) -> str:
        ...
    def bounds_hi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Upper corner of that box in O [m].
        """
    def bounds_lo(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Lower corner of that box in O [m].
        """
    def extent(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Edge lengths of the axis-aligned box in O around the shape [m] (nan for a mesh).
        """
    def face_hi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Upper (y, z) corner of the gripped face in O [m].
        """
    def face_lo(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Lower (y, z) corner of the gripped face in O [m] (contains the grasp point).
        """
    def inertia_cog(self) -> float:
        """
        Inertia in use about the axis through the CoG along x_O [kg m^2].
        """
    def inertia_grasp_point(self) -> float:
        """
        Inertia about the pivot axis through the grasp point [kg m^2].
        """
    def validate(self, what: str = 'object') -> None:
        """
        ValueError naming `what`, the object and the bad field unless it is usable.
        """
    @property
    def X_OS(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Pose of the shape in O (4x4).
        """
    @X_OS.setter
    def X_OS(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> None:
        ...
    @property
    def description(self) -> str:
        """
        Free text.
        """
    @description.setter
    def description(self, arg0: str) -> None:
        ...
    @property
    def inertia(self) -> float:
        """
        Inertia about the axis through the CoG along x_O [kg m^2]; nan: the uniform solid's (inertia_cog()).
        """
    @inertia.setter
    def inertia(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        [kg]
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu(self) -> float:
        """
        Nominal friction coefficient pad/object [-].
        """
    @mu.setter
    def mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        Name (its obstacle's name in a scene).
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def p_OCog(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        CoG offset from the grasp point in O [m].
        """
    @p_OCog.setter
    def p_OCog(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def shape(self) -> Shape:
        """
        Collision shape (in its frame S).
        """
    @shape.setter
    def shape(self, arg0: Shape) -> None:
        ...
    @property
    def width(self) -> float:
        """
        Width between the pads when grasped [m].
        """
    @width.setter
    def width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RobotModel:
    """
    Whole-body kinematic model: URDF -> KDL chain root..tip, plus the virtual pivot joint while an object is attached.
    """
    @staticmethod
    def _load_default(urdf_path: str) -> RobotModel:
        """
        Load the bundled robot from its URDF path (use default()).
        """
    @staticmethod
    def cache_dir(options: ModelOptions = ...) -> str:
        """
        The cache folder for derived mesh files and matrices: options.cache_dir, else $PIVOTPLAN_CACHE_DIR, $XDG_CACHE_HOME/pivotplan, ~/.cache/pivotplan.
        """
    @staticmethod
    def default() -> RobotModel:
        """
        The bundled Donbot-like robot: base x, y, yaw + UR5 + WSG-50-like gripper (9 dofs),
            as its config data/urdf/donbot.yaml describes it.
        """
    @staticmethod
    def from_urdf(path: typing.Any, root: str | None = None, tip: str | None = None, *, config: typing.Any = None, **overrides: typing.Any) -> RobotModel:
        """
        Load a URDF with a robot config and keyword overrides.
        
            ``path``: the URDF file (str or path-like; None: the config's ``urdf``). ``config``: a
            YAML file (see the module docstring), a RobotConfig or a mapping; root and
            tip (positional, as before) and keyword arguments override its fields. Keywords: root,
            tip, base_joints, pivot_joint, pivot_axis, pivot_velocity_limit, finger_joints,
            max_gripper_opening, gripper_opening, security_margin, object_margin, meshes ('hull',
            'exact'; every mesh link), link_meshes ({link: mode}), package_dirs, cache_dir.
            Raises ValueError naming the file and field, link or joint on bad input.
            
        """
    @staticmethod
    def from_urdf_options(path: str, root: str, tip: str, options: ModelOptions = ...) -> RobotModel:
        """
        Load a URDF file and extract the chain root..tip with ModelOptions (from_urdf takes keyword arguments and a robot config YAML). Raises ValueError naming the file, link, joint or collision element on bad input.
        """
    def mesh_summary(self) -> str:
        """
        One line per URDF mesh element: what it became and the volume that added.
        """
    @staticmethod
    def resolve_package_url(url: str, options: ModelOptions = ...) -> str:
        """
        Absolute path of a package://<pkg>/<file> URL: options.package_dirs, then ROS_PACKAGE_PATH, then AMENT_PREFIX_PATH (<prefix>/share/<pkg>). ValueError naming the package and where it looked.
        """
    def __copy__(self) -> RobotModel:
        """
        copy()
        """
    def attach_object(self, object: ObjectModel) -> None:
        """
        Attach a grasped ObjectModel through the pivot joint (the last dof): frame O at the grasp point, x_O the closing axis; a width > 0 sets the gripper opening.
        """
    def copy(self) -> RobotModel:
        """
        An independent copy of the model (attached object and opening included).
        """
    def detach_object(self) -> None:
        """
        Remove the attached object and the pivot joint.
        """
    def forward_kinematics(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], frame: str) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Pose X_WF of a frame in the root frame W (4x4) for q [rad, m].
        """
    def frame_parent(self, frame: str) -> str:
        """
        The parent frame of a frame ('' for the root).
        """
    def frame_poses(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> dict:
        """
        Poses of all frames in W: dict name -> 4x4.
        """
    def is_base_dof(self, i: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        True if dof i is one of the mobile base's joints (model metadata).
        """
    def jacobian(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], frame: str, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, n]"]:
        """
        Geometric Jacobian (6 x dof) of a point fixed on the frame, given in the frame's coordinates [m] (default its origin). Rows: linear velocity x y z [m/s], angular velocity x y z [rad/s], both in W.
        """
    @property
    def R_TC(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Closing frame C in the tool frame T (3x3): x_C the pivot (closing) axis, z_C = z_T the approach axis; the identity when the tool closes along x_T.
        """
    @property
    def base_joints(self) -> list[str]:
        """
        The mobile base's joints (x, y, yaw; empty: a fixed base).
        """
    @property
    def collision_geometries(self) -> list[CollisionGeometry]:
        """
        Collision geometry of the links and of the attached object.
        """
    @property
    def dof(self) -> int:
        """
        Number of degrees of freedom (pivot joint included while held).
        """
    @property
    def frames(self) -> list[str]:
        """
        Names of all frames (links, and the object while attached), parents first.
        """
    @property
    def gripper_opening(self) -> float:
        """
        Distance between the finger pads [m] (the fingers are frozen at half of it).
        """
    @gripper_opening.setter
    def gripper_opening(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def has_object(self) -> bool:
        """
        True while an object is attached.
        """
    @property
    def joint_names(self) -> list[str]:
        """
        Names of the dofs in q order.
        """
    @property
    def joint_types(self) -> list[str]:
        """
        Types of the dofs: 'revolute', 'continuous' or 'prismatic'.
        """
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Lower position limits [rad or m]; -inf for continuous joints.
        """
    @property
    def mesh_report(self) -> list[MeshReport]:
        """
        What became of each URDF mesh collision element (list of MeshReport).
        """
    @property
    def object(self) -> ObjectModel:
        """
        A copy of the attached ObjectModel (ValueError if none).
        """
    @property
    def object_cog(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        CoG offset from the grasp point in O [m] (ValueError if none).
        """
    @property
    def object_mass(self) -> float:
        """
        Mass of the attached object [kg] (ValueError if none).
        """
    @property
    def options(self) -> ModelOptions:
        """
        A copy of the model's ModelOptions (robot metadata: base joints, fingers, pivot joint and axis, margins, mesh handling).
        """
    @property
    def pivot_index(self) -> int:
        """
        Index of the pivot joint in q, -1 when no object is attached.
        """
    @property
    def pivot_joint(self) -> str:
        """
        Name of the virtual pivot joint.
        """
    @property
    def robot_dof(self) -> int:
        """
        Number of robot dofs (the pivot joint excluded).
        """
    @property
    def root(self) -> str:
        """
        Root frame W.
        """
    @property
    def source(self) -> str:
        """
        The URDF file the model came from.
        """
    @property
    def tip(self) -> str:
        """
        Tip frame T (the tool frame between the fingertips).
        """
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Upper position limits [rad or m]; +inf for continuous joints.
        """
    @property
    def velocity_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Velocity limits [rad/s or m/s].
        """
class SupportFace:
    """
    An upward face of an obstacle: face frame F (origin at its centre, z_F the outward normal), a rectangle or a disc.
    """
    def covers(self, xy_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> bool:
        """
        True if the vertical through xy_W [m] meets the face.
        """
    def distance(self, p_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> float:
        """
        Distance [m] from p_W [m] to the face.
        """
    def height_at(self, xy_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        """
        Height [m] of the face's plane on the vertical through xy_W [m].
        """
    @property
    def X_WF(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Face frame (4x4).
        """
    @property
    def disc(self) -> bool:
        """
        True for a cylinder's end disc.
        """
    @property
    def half_extent(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Half edge lengths along x_F, y_F [m] (disc: radius, radius).
        """
    @property
    def obstacle(self) -> str:
        """
        The obstacle's name.
        """
class Obstacle:
    """
    A named collision shape at a pose X_WS in the world: furniture and the items standing in it (the one obstacle type).
    """
    def __init__(self, name: str, shape: Shape, X_WS: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> None:
        """
        Validated: ValueError naming the obstacle on a bad shape or pose.
        """
    def __repr__(self) -> str:
        ...
    def support_face(self) -> SupportFace | None:
        """
        The flat upward face (SupportFace) an object can stand on, or None (spheres, capsules, meshes, tilted shapes).
        """
    def top_z(self) -> float:
        """
        Height of the shape's highest point in W [m].
        """
    @property
    def X_WS(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Pose of the shape in W (4x4).
        """
    @property
    def name(self) -> str:
        """
        Name (unique in a scene).
        """
    @property
    def shape(self) -> Shape:
        """
        Shape.
        """
class SupportResult:
    """
    What PlanningScene.find_support found.
    """
    def describe(self) -> str:
        """
        One line for messages.
        """
    @property
    def gap(self) -> float:
        """
        Bottom - support height [m].
        """
    @property
    def nearest(self) -> str:
        """
        Unsupported: the obstacle with the nearest support face.
        """
    @property
    def nearest_distance(self) -> float:
        """
        To that face [m].
        """
    @property
    def nearest_height(self) -> float:
        """
        Its centre's z [m].
        """
    @property
    def support(self) -> str:
        """
        The supporting obstacle.
        """
    @property
    def supported(self) -> bool:
        """
        True if an obstacle supports it.
        """
class SceneDiff:
    """
    A change of the world that a plan's execution causes.
    """
    def __init__(self) -> None:
        """
        Empty.
        """
    @property
    def added(self) -> list[Obstacle]:
        """
        Obstacles added.
        """
    @added.setter
    def added(self, arg0: collections.abc.Sequence[Obstacle]) -> None:
        ...
    @property
    def empty(self) -> bool:
        """
        True if it changes nothing.
        """
    @property
    def removed(self) -> list[str]:
        """
        Obstacle names removed.
        """
    @removed.setter
    def removed(self, arg0: collections.abc.Sequence[str]) -> None:
        ...
    @property
    def robot_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The robot's new configuration (empty: unchanged).
        """
    @robot_state.setter
    def robot_state(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class PlanningScene:
    """
    The world a plan is made in: obstacles (ordered) and the robot's configuration. Planning only reads it; apply() changes it.
    """
    def __init__(self, obstacles: collections.abc.Sequence[Obstacle] = [], robot_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] = ...) -> None:
        """
        Validated (unique names, valid shapes and poses).
        """
    def add_obstacle(self, obstacle: Obstacle) -> None:
        """
        Add an obstacle (ValueError if the name exists).
        """
    def apply(self, diff: SceneDiff) -> None:
        """
        Apply a SceneDiff atomically (ValueError and no change on a bad diff).
        """
    def copy(self) -> PlanningScene:
        """
        An independent copy.
        """
    def find_support(self, shape: Shape, X_WS: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"], p_WCog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], tolerance: typing.SupportsFloat | typing.SupportsIndex, exclude: collections.abc.Sequence[str] = []) -> SupportResult:
        """
        Which obstacle supports a shape at X_WS (4x4) with its centre of gravity p_WCog [m]: a support face under the CoG, the bottom at most `tolerance` [m] above it.
        """
    def has_obstacle(self, name: str) -> bool:
        """
        True if present.
        """
    def move_obstacle(self, name: str, X_WS: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> None:
        """
        Move an obstacle to X_WS (4x4).
        """
    def obstacle(self, name: str) -> Obstacle:
        """
        The obstacle named `name` (ValueError listing the names if absent).
        """
    def remove_obstacle(self, name: str) -> None:
        """
        Remove an obstacle (ValueError if absent).
        """
    @property
    def obstacles(self) -> list[Obstacle]:
        """
        Obstacles, in order.
        """
    @property
    def robot_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The robot's configuration [rad, m] (robot dofs).
        """
    @robot_state.setter
    def robot_state(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def version(self) -> int:
        """
        Incremented by every change.
        """
class AcmStats:
    """
    What AllowedCollisionMatrix.compute did.
    """
    @property
    def bounding_culls(self) -> int:
        """
        Pair checks settled by bounding spheres alone.
        """
    @property
    def decided_skips(self) -> int:
        """
        Pair checks skipped because the pair was already decided.
        """
    @property
    def narrowphase_calls(self) -> int:
        """
        FCL distance queries.
        """
    @property
    def sampled_geometry_pairs(self) -> int:
        """
        Geometry pairs on body pairs left to sampling.
        """
    @property
    def samples(self) -> int:
        """
        Configurations sampled.
        """
class DistancePair:
    """
    A pair of geometries closer than the influence distance. distance [m] signed (< 0: penetration depth); p_WA, p_WB witness points in the world [m]; n_W unit normal from A to B, so that d(distance)/dt = n_W . (v_B - v_A).
    """
    def __repr__(self) -> str:
        ...
    @property
    def a(self) -> int:
        """
        Geometry index of A (a robot or object geometry).
        """
    @property
    def b(self) -> int:
        """
        Geometry index of B (robot or environment).
        """
    @property
    def body_a(self) -> int:
        """
        Body index of A.
        """
    @property
    def body_b(self) -> int:
        """
        Body index of B, -1 for the environment.
        """
    @property
    def distance(self) -> float:
        """
        Signed distance [m]: > 0 separation, < 0 minus the penetration depth.
        """
    @property
    def n_W(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Unit normal from A to B in the world.
        """
    @property
    def p_WA(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Witness point on A in the world [m].
        """
    @property
    def p_WB(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Witness point on B in the world [m].
        """
class AllowedCollisionMatrix:
    """
    Body pairs excluded from collision checking, each with a reason ('adjacent', 'never', 'always', 'object', 'user', 'disallowed').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def cache_key(model: RobotModel, samples: typing.SupportsInt | typing.SupportsIndex = 2000, seed: typing.SupportsInt | typing.SupportsIndex = 1, always_fraction: typing.SupportsFloat | typing.SupportsIndex = 1.0, object_touch_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.002) -> str:
        """
        The 16-hex-digit key cached() files the matrix under.
        """
    @staticmethod
    def cached(model: RobotModel, samples: typing.SupportsInt | typing.SupportsIndex = 2000, seed: typing.SupportsInt | typing.SupportsIndex = 1, always_fraction: typing.SupportsFloat | typing.SupportsIndex = 1.0, object_touch_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.002, cache_dir: str = '') -> AllowedCollisionMatrix:
        """
        compute() once per robot: the robot's matrix is kept in <cache_dir>/acm-<key>.yaml (key = cache_key(...): URDF text, chain, geometry, mesh contents, options) and read back by later calls; cache_dir '' : RobotModel.cache_dir(model.options). An attached object's contacts are added after the cache.
        """
    @staticmethod
    def compute(model: RobotModel, samples: typing.SupportsInt | typing.SupportsIndex = 2000, seed: typing.SupportsInt | typing.SupportsIndex = 1, always_fraction: typing.SupportsFloat | typing.SupportsIndex = 1.0, object_touch_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.002) -> AllowedCollisionMatrix:
        """
        Compute the matrix of a robot: adjacent bodies (rigid groups and the groups one joint connects), pairs that never collide / collide in at least always_fraction of `samples` random configurations (deterministic for a seed), and with an object attached the bodies within object_touch_tolerance [m] of it.
        """
    @staticmethod
    def compute_with_stats(model: RobotModel, samples: typing.SupportsInt | typing.SupportsIndex = 2000, seed: typing.SupportsInt | typing.SupportsIndex = 1, always_fraction: typing.SupportsFloat | typing.SupportsIndex = 1.0, object_touch_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.002) -> tuple[AllowedCollisionMatrix, AcmStats]:
        """
        compute() and what it did: (matrix, AcmStats).
        """
    @staticmethod
    def from_string(text: str, source: str = '<string>') -> AllowedCollisionMatrix:
        """
        Parse to_string()'s text; ValueError names `source` and the line.
        """
    @staticmethod
    def load(path: str) -> AllowedCollisionMatrix:
        """
        Read a file written by save().
        """
    def __eq__(self, other: AllowedCollisionMatrix) -> bool:
        """
        Same entries.
        """
    def __init__(self) -> None:
        """
        An empty matrix: every pair is checked.
        """
    def __len__(self) -> int:
        """
        Number of entries.
        """
    def allow(self, a: str, b: str) -> None:
        """
        Allow a pair of bodies (by name): it is not checked.
        """
    def disallow(self, a: str, b: str) -> None:
        """
        Force a pair of bodies to be checked, overriding any rule.
        """
    def entries(self) -> list:
        """
        All entries as (body_a, body_b, reason) tuples, sorted.
        """
    def is_allowed(self, a: str, b: str) -> bool:
        """
        True if the pair of bodies is not checked.
        """
    def reason(self, a: str, b: str) -> typing.Any:
        """
        The pair's reason string, or None if it has no entry.
        """
    def save(self, path: str) -> None:
        """
        Write the YAML text to a file.
        """
    def to_string(self) -> str:
        """
        The matrix as YAML text (see from_string).
        """
class CollisionWorld:
    """
    FCL collision world of a RobotModel (its links and attached object) and static environment objects. Build a new one after attaching or detaching an object.
    """
    def __init__(self, model: RobotModel, acm: AllowedCollisionMatrix | None = None, mesh_mode: str = 'auto', allow_object_contacts: bool = True, distance_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09, narrowphase: str = 'gjk') -> None:
        """
        model: the RobotModel; acm: an AllowedCollisionMatrix (None: check every pair); mesh_mode 'auto' (convex pieces where convex, else BVH) or 'bvh'; allow_object_contacts: also allow the attached object against the bodies touching it; distance_tolerance: GJK termination [m]; narrowphase 'gjk' (separated convex pairs by the library's GJK, the rest by FCL) or 'fcl' (every pair by FCL).
        """
    def add_environment_object(self, name: str, shape: Shape, X_WS: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> int:
        """
        Add a static object: a Shape at pose X_WS (4x4, metres). Returns its geometry index.
        """
    def any_collision(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], margin: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> bool:
        """
        True if a relevant pair is closer than margin [m] at q (0: penetrating or touching).
        """
    def clear_environment(self) -> None:
        """
        Remove all environment objects.
        """
    def distances(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], influence_distance: typing.SupportsFloat | typing.SupportsIndex) -> list[DistancePair]:
        """
        All relevant pairs closer than influence_distance [m] at configuration q [rad, m], as a list of DistancePair sorted by (a, b).
        """
    def geometry_body(self, g: typing.SupportsInt | typing.SupportsIndex) -> str:
        """
        Body (frame) name of a geometry, '' for an environment object.
        """
    def geometry_index(self, name: str) -> int:
        """
        Index of a geometry by name (ValueError if unknown).
        """
    def geometry_pose(self, g: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        World pose (4x4, metres) of a geometry at the last query.
        """
    def is_pair_checked(self, a: typing.SupportsInt | typing.SupportsIndex, b: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        True if distances() considers the pair (a: robot geometry).
        """
    def min_distance(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> DistancePair:
        """
        The closest relevant pair at q (exact; distance = inf and a = -1 if none).
        """
    def num_bvh_pieces(self, g: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        How many pieces of a geometry are BVH trees (non-convex triangles).
        """
    def num_pieces(self, g: typing.SupportsInt | typing.SupportsIndex) -> int:
        """
        Number of FCL objects (convex pieces or BVH trees) of a geometry.
        """
    def pair_distance(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], a: typing.SupportsInt | typing.SupportsIndex, b: typing.SupportsInt | typing.SupportsIndex) -> DistancePair:
        """
        Distance of one pair of geometries at q regardless of the matrix (a: robot geometry).
        """
    def remove_environment_object(self, name: str) -> None:
        """
        Remove an environment object without a rebuild (index reserved).
        """
    def reset_warm_start(self) -> None:
        """
        Forget each pair's last GJK direction: the next distances depend on q alone.
        """
    def set_environment_pose(self, name: str, X_WS: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> None:
        """
        Move an environment object without a rebuild.
        """
    def sync_environment(self, obstacles: collections.abc.Sequence[Obstacle]) -> None:
        """
        Make the environment equal to the obstacles (by name).
        """
    @property
    def acm(self) -> AllowedCollisionMatrix:
        """
        The AllowedCollisionMatrix in use (a copy).
        """
    @property
    def geometry_names(self) -> list[str]:
        """
        Names of all geometries by index.
        """
    @property
    def num_geometries(self) -> int:
        """
        Number of geometries (robot first, then environment).
        """
    @property
    def num_robot_geometries(self) -> int:
        """
        Number of robot and object geometries.
        """
class LimitSurface:
    """
    Normalized limit surface of a soft circular pad with pressure (1 - r^k)^(1/k) (Goyal et al. 1991; Costanzo et al. 2018/2019).
    """
    @staticmethod
    def compute_xi(k: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex = 200000) -> float:
        """
        xi_nu by radial quadrature [-].
        """
    @staticmethod
    def integrate(k: typing.SupportsFloat | typing.SupportsIndex, c: typing.SupportsFloat | typing.SupportsIndex, n_r: typing.SupportsInt | typing.SupportsIndex = 200, n_phi: typing.SupportsInt | typing.SupportsIndex = 256) -> tuple[float, float]:
        """
        Numerical integral: (ft_n, tau_n) for the centre of rotation at c (normalized by the contact radius; inf for translation).
        """
    def __init__(self, k: typing.SupportsFloat | typing.SupportsIndex = 4.0, table_size: typing.SupportsInt | typing.SupportsIndex = 257) -> None:
        """
        Build the table by numerical integration. k > 0 (inf: uniform pressure).
        """
    def at(self, c: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
        """
        Fast (ft_n, tau_n) for the centre of rotation at c >= 0.
        """
    def contains(self, ft_n: typing.SupportsFloat | typing.SupportsIndex, tau_n: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        True if the normalized point is inside or on the limit surface.
        """
    def force_at(self, tau_n: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Boundary ft_n at normalized torque tau_n [-].
        """
    def max_torque(self, fn: typing.SupportsFloat | typing.SupportsIndex, mu: typing.SupportsFloat | typing.SupportsIndex, delta: typing.SupportsFloat | typing.SupportsIndex, gamma: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        tau_max = 2 mu xi delta fn^(1+gamma) [N m]; fn [N], delta [m/N^gamma].
        """
    def min_normal_force(self, ft: typing.SupportsFloat | typing.SupportsIndex, tau: typing.SupportsFloat | typing.SupportsIndex, mu: typing.SupportsFloat | typing.SupportsIndex, delta: typing.SupportsFloat | typing.SupportsIndex, gamma: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Minimum normal force [N] keeping ft [N] and tau [N m] inside the limit surface (NaN on bad input).
        """
    def torque_at(self, ft_n: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Boundary tau_n at normalized force ft_n [-].
        """
    @property
    def k(self) -> float:
        """
        Pressure exponent [-].
        """
    @property
    def table_size(self) -> int:
        """
        Table nodes.
        """
    @property
    def xi(self) -> float:
        """
        xi_nu: tau_max = 2 mu xi delta fn^(1+gamma) [-].
        """
class PadParams:
    """
    Soft pad: contact radius rho = delta fn^gamma, pressure exponent k.
    """
    def __init__(self, delta: typing.SupportsFloat | typing.SupportsIndex = 0.005, gamma: typing.SupportsFloat | typing.SupportsIndex = 0.28, k: typing.SupportsFloat | typing.SupportsIndex = 4.0) -> None:
        """
        delta [m/N^gamma], gamma [-] in (0, 1), k [-] > 0.
        """
    def __repr__(self) -> str:
        ...
    @property
    def delta(self) -> float:
        """
        Contact radius coefficient [m/N^gamma].
        """
    @delta.setter
    def delta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        """
        Contact radius exponent [-].
        """
    @gamma.setter
    def gamma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k(self) -> float:
        """
        Pressure exponent [-].
        """
    @k.setter
    def k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SlipObserverParams:
    """
    Rotational slip model and EKF noise (SI units).
    """
    def __init__(self) -> None:
        """
        Defaults.
        """
    @property
    def abs_eps(self) -> float:
        """
        |omega| smoothing [rad/s].
        """
    @abs_eps.setter
    def abs_eps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cog(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        CoG offset (y, z) in O [m].
        """
    @cog.setter
    def cog(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def inertia(self) -> float:
        """
        Inertia about x_T through the grasp point [kg m^2].
        """
    @inertia.setter
    def inertia(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p0(self) -> float:
        """
        Initial covariance.
        """
    @p0.setter
    def p0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_omega(self) -> float:
        """
        Process noise of omega [rad^2/s^3].
        """
    @q_omega.setter
    def q_omega(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_theta(self) -> float:
        """
        Process noise of theta [rad^2/s].
        """
    @q_theta.setter
    def q_theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_z(self) -> float:
        """
        Process noise of z [rad^2/s].
        """
    @q_z.setter
    def q_z(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r_tau(self) -> float:
        """
        Measurement variance [N^2 m^2].
        """
    @r_tau.setter
    def r_tau(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma0(self) -> float:
        """
        LuGre stiffness [N m/rad].
        """
    @sigma0.setter
    def sigma0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma1(self) -> float:
        """
        LuGre damping [N m s/rad].
        """
    @sigma1.setter
    def sigma1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sigma2(self) -> float:
        """
        Viscous friction [N m s/rad].
        """
    @sigma2.setter
    def sigma2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GraspCommand:
    """
    A command to the grasp controller (the one vocabulary of plans, the modality switch, the simulator and the devices).
    
    Members:
    
      Open
    
      Grasp
    
      Hold
    
      SlipAvoidance
    
      SlipAvoidanceDynamic
    
      Pivot
    
      Release
    """
    Grasp: typing.ClassVar[GraspCommand]
    Hold: typing.ClassVar[GraspCommand]
    Open: typing.ClassVar[GraspCommand]
    Pivot: typing.ClassVar[GraspCommand]
    Release: typing.ClassVar[GraspCommand]
    SlipAvoidance: typing.ClassVar[GraspCommand]
    SlipAvoidanceDynamic: typing.ClassVar[GraspCommand]
    __members__: typing.ClassVar[dict[str, GraspCommand]]
    @typing.overload
    def __eq__(self, other: GraspCommand) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GraspCommand) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GraspCommandEvent:
    """
    A GraspCommand at a time of a plan.
    """
    def __init__(self, t: typing.SupportsFloat | typing.SupportsIndex, command: GraspCommand, value: typing.SupportsFloat | typing.SupportsIndex = 0.0, sample: typing.SupportsInt | typing.SupportsIndex = -1) -> None:
        """
        t [s], command, value (force [N] for Grasp / Hold), sample (-1: none).
        """
    def __repr__(self) -> str:
        ...
    @property
    def command(self) -> GraspCommand:
        """
        GraspCommand.
        """
    @command.setter
    def command(self, arg0: GraspCommand) -> None:
        ...
    @property
    def sample(self) -> int:
        """
        Trajectory sample index (-1: none).
        """
    @sample.setter
    def sample(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def t(self) -> float:
        """
        [s]
        """
    @t.setter
    def t(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def value(self) -> float:
        """
        Force [N] for Grasp / Hold.
        """
    @value.setter
    def value(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GraspMode:
    """
    Grasp state machine modes.
    
    Members:
    
      Open
    
      Grasping
    
      Holding
    
      SlipAvoidance
    
      Pivoting
    
      Releasing
    """
    Grasping: typing.ClassVar[GraspMode]
    Holding: typing.ClassVar[GraspMode]
    Open: typing.ClassVar[GraspMode]
    Pivoting: typing.ClassVar[GraspMode]
    Releasing: typing.ClassVar[GraspMode]
    SlipAvoidance: typing.ClassVar[GraspMode]
    __members__: typing.ClassVar[dict[str, GraspMode]]
    @typing.overload
    def __eq__(self, other: GraspMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GraspMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ControlStatus:
    """
    Result of a controller step.
    
    Members:
    
      Ok
    
      Saturated
    
      NonFiniteInput
    
      InvalidTimeStep
    
      TimeStepTooLarge
    
      ImplausibleWrench
    
      ContactLost
    
      NonFiniteResult
    """
    ContactLost: typing.ClassVar[ControlStatus]
    ImplausibleWrench: typing.ClassVar[ControlStatus]
    InvalidTimeStep: typing.ClassVar[ControlStatus]
    NonFiniteInput: typing.ClassVar[ControlStatus]
    NonFiniteResult: typing.ClassVar[ControlStatus]
    Ok: typing.ClassVar[ControlStatus]
    Saturated: typing.ClassVar[ControlStatus]
    TimeStepTooLarge: typing.ClassVar[ControlStatus]
    __members__: typing.ClassVar[dict[str, ControlStatus]]
    @typing.overload
    def __eq__(self, other: ControlStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ControlStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class FingerCombination:
    """
    How per-finger minima combine into the grasp force (sum over the pads): Sum m0 + m1, Max 2 max(m0, m1).
    
    Members:
    
      Sum
    
      Max
    """
    Max: typing.ClassVar[FingerCombination]
    Sum: typing.ClassVar[FingerCombination]
    __members__: typing.ClassVar[dict[str, FingerCombination]]
    @typing.overload
    def __eq__(self, other: FingerCombination) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: FingerCombination) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SlipControllerParams:
    """
    Grasp controller parameters (SI units).
    """
    def __init__(self) -> None:
        """
        Defaults.
        """
    @property
    def approach_force(self) -> float:
        """
        Command while closing [N].
        """
    @approach_force.setter
    def approach_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def combine(self) -> FingerCombination:
        """
        FingerCombination of the minima.
        """
    @combine.setter
    def combine(self, arg0: FingerCombination) -> None:
        ...
    @property
    def contact_force(self) -> float:
        """
        Measured grasp force that counts as contact [N].
        """
    @contact_force.setter
    def contact_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dynamic_max(self) -> float:
        """
        Dynamic part saturation [N].
        """
    @dynamic_max.setter
    def dynamic_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ki(self) -> float:
        """
        Dynamic pseudo-integral gain [N/rad].
        """
    @ki.setter
    def ki(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        Dynamic proportional gain [N s/rad].
        """
    @kp.setter
    def kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def leak_time(self) -> float:
        """
        Pseudo-integral leak time [s].
        """
    @leak_time.setter
    def leak_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_force(self) -> float:
        """
        Grasp force cap [N].
        """
    @max_force.setter
    def max_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_time_step(self) -> float:
        """
        Largest accepted dt [s] (<= 0.1).
        """
    @max_time_step.setter
    def max_time_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_wrench(self) -> float:
        """
        Largest plausible wrench component [N, N m].
        """
    @max_wrench.setter
    def max_wrench(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_force(self) -> float:
        """
        Grasp force floor [N].
        """
    @min_force.setter
    def min_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu(self) -> float:
        """
        Friction coefficient [-].
        """
    @mu.setter
    def mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def observer(self) -> SlipObserverParams:
        """
        SlipObserverParams.
        """
    @observer.setter
    def observer(self, arg0: SlipObserverParams) -> None:
        ...
    @property
    def omega_deadband(self) -> float:
        """
        Slip velocity deadband [rad/s].
        """
    @omega_deadband.setter
    def omega_deadband(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pads(self) -> list[PadParams]:
        """
        The two PadParams (list of 2).
        """
    @pads.setter
    def pads(self, arg1: collections.abc.Sequence[PadParams]) -> None:
        ...
    @property
    def pivot_gain(self) -> float:
        """
        Gain on the torque-free minimum (pivoting) [-], 1: none.
        """
    @pivot_gain.setter
    def pivot_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ramp_rate(self) -> float:
        """
        Ramp rate [N/s].
        """
    @ramp_rate.setter
    def ramp_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def safety_gain(self) -> float:
        """
        Slipping-avoidance gain on the minimum force [-].
        """
    @safety_gain.setter
    def safety_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SlipController:
    """
    Grasp controller: slipping avoidance (static + dynamic) and gripper pivoting behind a state machine.
    """
    @staticmethod
    def measured_grasp_force(wrench0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], wrench1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> float:
        """
        Measured grasp force 2 min(|fx0|, |fx1|) [N] (the sum convention).
        """
    def __init__(self, params: SlipControllerParams) -> None:
        """
        Validate params (ValueError naming the field) and build the limit surfaces.
        """
    def apply(self, command: GraspCommand, value: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> bool:
        """
        Execute a GraspCommand (value: force [N] for Grasp / Hold); False if refused.
        """
    def finger_min_force(self, finger: typing.SupportsInt | typing.SupportsIndex, wrench: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> float:
        """
        Minimum normal force of one finger for its wrench [N] (no gain, floor or cap).
        """
    def grasp(self, target_force: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        Close until contact, then ramp to target_force [N]. Returns acceptance.
        """
    def hold(self, force: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        Hold a constant force [N] (in contact).
        """
    def last(self) -> dict:
        """
        Output of the last step (dict, as step_full).
        """
    def open(self) -> None:
        """
        Open at once (force 0).
        """
    def release(self) -> bool:
        """
        Ramp the force to zero, then open.
        """
    def start_pivoting(self) -> bool:
        """
        Gripper pivoting, entered by a ramp. Returns acceptance.
        """
    def start_slip_avoidance(self, dynamic: bool = False) -> bool:
        """
        Slipping avoidance; dynamic adds the observer-based part. Returns acceptance.
        """
    def step(self, wrench0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], wrench1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        One step with the finger wrenches (fx fy fz mx my mz in T [N, N m]) and dt [s]; returns the force command [N]. See last() for the full output.
        """
    def step_full(self, wrench0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], wrench1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dt: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        Like step, returning a dict: force, fn_sa, fn_gp, fn_static, fn_dynamic, fn_measured [N] (grasp forces: sums over the pads), slip_velocity [rad/s], slip_angle [rad], mode, status.
        """
    @property
    def mode(self) -> GraspMode:
        """
        Current GraspMode.
        """
    @property
    def params(self) -> SlipControllerParams:
        """
        The parameters (copy).
        """
class PivotEstimatorParams:
    """
    Pivot angle estimator and corrective-window decision (SI).
    """
    def __init__(self) -> None:
        """
        Defaults.
        """
    @property
    def close_threshold(self) -> float:
        """
        Error closing it [rad].
        """
    @close_threshold.setter
    def close_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cog(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        CoG offset (y, z) in O [m].
        """
    @cog.setter
    def cog(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def filter_time(self) -> float:
        """
        Error low-pass time constant [s].
        """
    @filter_time.setter
    def filter_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_window(self) -> float:
        """
        Longest window [s].
        """
    @max_window.setter
    def max_window(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_load(self) -> float:
        """
        Smallest load with an estimate [N].
        """
    @min_load.setter
    def min_load(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_window(self) -> float:
        """
        Shortest window [s].
        """
    @min_window.setter
    def min_window(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def open_delay(self) -> float:
        """
        Time above open_threshold before opening [s].
        """
    @open_delay.setter
    def open_delay(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def open_threshold(self) -> float:
        """
        Error opening a window [rad].
        """
    @open_threshold.setter
    def open_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PivotAngleEstimator:
    """
    Object-to-finger angle from the sensed wrenches (torque sign and CoG lever arm) and the corrective pivoting window decision.
    """
    @staticmethod
    def angle_from_load(F: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], tau: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        """
        theta [rad] from the load F (y, z) [N], moment tau [N m] and CoG (y, z) [m]; NaN if undefined.
        """
    def __init__(self, params: PivotEstimatorParams) -> None:
        """
        Validate params (ValueError naming the field).
        """
    def reset(self) -> None:
        """
        Forget the state.
        """
    def update(self, wrench0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], wrench1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], planned_angle: typing.SupportsFloat | typing.SupportsIndex, planned_pivoting: bool, dt: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        One update: finger wrenches (T, [N, N m]), planned angle [rad], whether the plan pivots now, dt [s]. Returns a dict: angle, error, filtered_error [rad], correcting, opened, closed, status.
        """
class ModalitySwitchOptions:
    """
    Options of the modality switch.
    """
    def __init__(self) -> None:
        ...
    @property
    def min_angle(self) -> float:
        """
        Pivoting segments turning less than this [rad] are slipping avoidance.
        """
    @min_angle.setter
    def min_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_duration(self) -> float:
        """
        Segments shorter than this [s] merge into their neighbour.
        """
    @min_duration.setter
    def min_duration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold(self) -> float:
        """
        |pivot velocity| above this [rad/s] means pivoting.
        """
    @threshold.setter
    def threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SwitchRuntimeStatus:
    """
    Status of a SwitchRuntime update.
    
    Members:
    
      Ok
    
      Finished
    
      BadInput
    
      Diverged
    """
    BadInput: typing.ClassVar[SwitchRuntimeStatus]
    Diverged: typing.ClassVar[SwitchRuntimeStatus]
    Finished: typing.ClassVar[SwitchRuntimeStatus]
    Ok: typing.ClassVar[SwitchRuntimeStatus]
    __members__: typing.ClassVar[dict[str, SwitchRuntimeStatus]]
    @typing.overload
    def __eq__(self, other: SwitchRuntimeStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SwitchRuntimeStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SwitchRuntimeOptions:
    """
    Options of SwitchRuntime.
    """
    def __init__(self) -> None:
        ...
    @property
    def divergence_tolerance(self) -> float:
        """
        Distance to the plan that counts as lost [rad or m].
        """
    @divergence_tolerance.setter
    def divergence_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def window(self) -> int:
        """
        Planned samples searched ahead of the progress.
        """
    @window.setter
    def window(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class SwitchRuntimeOutput:
    """
    Result of one SwitchRuntime update.
    """
    @property
    def distance(self) -> float:
        """
        Distance to it [rad or m].
        """
    @property
    def event(self) -> GraspCommandEvent:
        """
        The event (if fired).
        """
    @property
    def fired(self) -> bool:
        """
        True if an event fired.
        """
    @property
    def progress(self) -> int:
        """
        Planned sample matched.
        """
    @property
    def status(self) -> SwitchRuntimeStatus:
        """
        SwitchRuntimeStatus.
        """
class SwitchRuntime:
    """
    Fires switch events as the executed joint states reach them.
    """
    def __init__(self, planned_q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], events: collections.abc.Sequence[GraspCommandEvent], options: SwitchRuntimeOptions = ...) -> None:
        """
        planned_q: samples x joints (the joints heard at run time, no pivot joint).
        """
    def reset(self) -> None:
        """
        Back to the start of the plan.
        """
    def update(self, t: typing.SupportsFloat | typing.SupportsIndex, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> SwitchRuntimeOutput:
        """
        Feed one joint-state sample (t [s], q); returns a SwitchRuntimeOutput.
        """
    @property
    def next_event(self) -> int:
        """
        Index of the next event to fire.
        """
class PivotCorrectionStatus:
    """
    Status of a PivotCorrection update.
    
    Members:
    
      Ok
    
      Idle
    
      LowLoad
    
      NonFiniteInput
    
      InvalidTimeStep
    """
    Idle: typing.ClassVar[PivotCorrectionStatus]
    InvalidTimeStep: typing.ClassVar[PivotCorrectionStatus]
    LowLoad: typing.ClassVar[PivotCorrectionStatus]
    NonFiniteInput: typing.ClassVar[PivotCorrectionStatus]
    Ok: typing.ClassVar[PivotCorrectionStatus]
    __members__: typing.ClassVar[dict[str, PivotCorrectionStatus]]
    @typing.overload
    def __eq__(self, other: PivotCorrectionStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: PivotCorrectionStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class PivotCorrectionParams:
    """
    Closed-loop pivot correction: estimator and retry delay.
    """
    def __init__(self) -> None:
        """
        Defaults.
        """
    @property
    def estimator(self) -> PivotEstimatorParams:
        """
        PivotEstimatorParams: CoG, thresholds [rad], window lengths [s].
        """
    @estimator.setter
    def estimator(self, arg0: PivotEstimatorParams) -> None:
        ...
    @property
    def retry_delay(self) -> float:
        """
        Passive time after a failed window [s].
        """
    @retry_delay.setter
    def retry_delay(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PivotCorrectionOutput:
    """
    Result of one update.
    """
    @property
    def angle(self) -> float:
        """
        Estimated object angle [rad].
        """
    @property
    def command(self) -> GraspCommand:
        """
        GraspCommand: Pivot (open) or the plan's slipping avoidance (close).
        """
    @property
    def correcting(self) -> bool:
        """
        A window is open.
        """
    @property
    def error(self) -> float:
        """
        Filtered estimate - planned angle [rad].
        """
    @property
    def issue(self) -> bool:
        """
        Send `command` now.
        """
    @property
    def status(self) -> PivotCorrectionStatus:
        """
        PivotCorrectionStatus.
        """
    @property
    def windows(self) -> int:
        """
        Windows opened so far.
        """
class PivotCorrection:
    """
    Opens short corrective pivoting windows when the angle estimated from the wrenches leaves the plan's (real-time safe).
    """
    def __init__(self, params: PivotCorrectionParams) -> None:
        """
        Validate params (ValueError naming the field).
        """
    def reset(self) -> None:
        """
        Forget the state.
        """
    def update(self, wrench0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], wrench1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], planned_angle: typing.SupportsFloat | typing.SupportsIndex, planned: GraspCommand, dt: typing.SupportsFloat | typing.SupportsIndex) -> PivotCorrectionOutput:
        """
        One tick: finger wrenches (T, [N, N m]), the plan's pivot angle [rad], the plan's modality command now (GraspCommand), dt [s]. Returns a PivotCorrectionOutput.
        """
class PlanStatus:
    """
    Outcome of a plan.
    
    Members:
    
      Success
    
      Infeasible
    
      Stuck
    
      MaxSteps
    
      SolverError
    
      InvalidInput
    
      VerificationFailed
    
      NotVertical
    """
    Infeasible: typing.ClassVar[PlanStatus]
    InvalidInput: typing.ClassVar[PlanStatus]
    MaxSteps: typing.ClassVar[PlanStatus]
    NotVertical: typing.ClassVar[PlanStatus]
    SolverError: typing.ClassVar[PlanStatus]
    Stuck: typing.ClassVar[PlanStatus]
    Success: typing.ClassVar[PlanStatus]
    VerificationFailed: typing.ClassVar[PlanStatus]
    __members__: typing.ClassVar[dict[str, PlanStatus]]
    @typing.overload
    def __eq__(self, other: PlanStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: PlanStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class CartesianGains:
    """
    Gain, caps and tolerances of Cartesian goals.
    """
    def __init__(self) -> None:
        ...
    @property
    def angle_tolerance(self) -> float:
        """
        [rad]
        """
    @angle_tolerance.setter
    def angle_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gain(self) -> float:
        """
        Error -> velocity gain [1/s].
        """
    @gain.setter
    def gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_angular_velocity(self) -> float:
        """
        [rad/s]
        """
    @max_angular_velocity.setter
    def max_angular_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_linear_velocity(self) -> float:
        """
        [m/s]
        """
    @max_linear_velocity.setter
    def max_linear_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_tolerance(self) -> float:
        """
        [m]
        """
    @position_tolerance.setter
    def position_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class JointLimitsOptions:
    """
    Joint limits as velocity bounds.
    """
    def __init__(self) -> None:
        ...
    @property
    def max_acceleration(self) -> float:
        """
        Arm and pivot joint acceleration limit [rad/s^2] (<= 0: none).
        """
    @max_acceleration.setter
    def max_acceleration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_base_acceleration(self) -> float:
        """
        Base joint acceleration limit [m/s^2, rad/s^2] (<= 0: none).
        """
    @max_base_acceleration.setter
    def max_base_acceleration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_gain(self) -> float:
        """
        Fraction of the remaining range one step may use [-].
        """
    @position_gain.setter
    def position_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_margin(self) -> float:
        """
        Distance kept from the position limits [rad or m].
        """
    @position_margin.setter
    def position_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_scale(self) -> float:
        """
        Fraction of the URDF velocity limits [-].
        """
    @velocity_scale.setter
    def velocity_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PlannerOptions:
    """
    Options of the velocity-resolved planner.
    """
    def __init__(self) -> None:
        ...
    @property
    def acm_samples(self) -> int:
        """
        Random samples for the allowed-collision matrix.
        """
    @acm_samples.setter
    def acm_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def base_cost(self) -> float:
        """
        Regularization cost of the base joints relative to the arm [-].
        """
    @base_cost.setter
    def base_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def collisions(self) -> bool:
        """
        Collision avoidance on.
        """
    @collisions.setter
    def collisions(self, arg0: bool) -> None:
        ...
    @property
    def damper_gain(self) -> float:
        """
        Fraction of (d - margin) one step may close [-].
        """
    @damper_gain.setter
    def damper_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> float:
        """
        Regularization of qd [-].
        """
    @damping.setter
    def damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        Step length [s].
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gains(self) -> CartesianGains:
        """
        CartesianGains.
        """
    @gains.setter
    def gains(self, arg0: CartesianGains) -> None:
        ...
    @property
    def goal_weight(self) -> float:
        """
        Weight of the goals [-].
        """
    @goal_weight.setter
    def goal_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def influence_distance(self) -> float:
        """
        Pairs closer than this get a damper row [m].
        """
    @influence_distance.setter
    def influence_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def limits(self) -> JointLimitsOptions:
        """
        JointLimitsOptions.
        """
    @limits.setter
    def limits(self, arg0: JointLimitsOptions) -> None:
        ...
    @property
    def max_steps(self) -> int:
        """
        Step budget per motion.
        """
    @max_steps.setter
    def max_steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_verticality_error(self) -> float:
        """
        Largest angle of the held object off vertical in a motion keeping it vertical (or the start's, if larger); beyond it the motion fails NotVertical [rad], > 0 (inf: no check).
        """
    @max_verticality_error.setter
    def max_verticality_error(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def object_margin(self) -> float:
        """
        Distance kept by the held object from the environment [m]; NaN (default): the robot's (margins.object), else 0.005.
        """
    @object_margin.setter
    def object_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pivot_cost(self) -> float:
        """
        Regularization cost of the pivot joint [-].
        """
    @pivot_cost.setter
    def pivot_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pivot_hold_cost(self) -> float:
        """
        Cost of pivot motion where the grasp angle should hold (lift, transport with a free goal angle) [-].
        """
    @pivot_hold_cost.setter
    def pivot_hold_cost(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pivot_weight(self) -> float:
        """
        Weight of the pivot verticality constraint [-].
        """
    @pivot_weight.setter
    def pivot_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def qp_tolerance(self) -> float:
        """
        ProxQP's absolute tolerance on the joint velocities [rad/s, m/s].
        """
    @qp_tolerance.setter
    def qp_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def security_margin(self) -> float:
        """
        Distance kept by the robot links [m]; NaN (default): the robot's (its config's margins.security), else 0.015.
        """
    @security_margin.setter
    def security_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def solver(self) -> str:
        """
        QP backend name ('' = default).
        """
    @solver.setter
    def solver(self, arg0: str) -> None:
        ...
    @property
    def stuck_steps(self) -> int:
        """
        Steps below stuck_velocity that count as stuck.
        """
    @stuck_steps.setter
    def stuck_steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stuck_velocity(self) -> float:
        """
        [rad/s or m/s] infinity norm.
        """
    @stuck_velocity.setter
    def stuck_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def verify(self) -> bool:
        """
        Verify single motions like pick and place (default True).
        """
    @verify.setter
    def verify(self, arg0: bool) -> None:
        ...
class Phase:
    """
    A named interval of a trajectory with its gripper command.
    """
    def __repr__(self) -> str:
        ...
    @property
    def command(self) -> GraspCommand:
        """
        That GraspCommand (Open, Grasp or Release).
        """
    @property
    def gripper_action(self) -> bool:
        """
        True if the phase starts with a gripper command.
        """
    @property
    def gripper_width(self) -> float:
        """
        Target opening [m].
        """
    @property
    def holding(self) -> bool:
        """
        True while the object is held.
        """
    @property
    def name(self) -> str:
        """
        Phase name.
        """
    @property
    def t_end(self) -> float:
        """
        [s]
        """
    @property
    def t_start(self) -> float:
        """
        [s]
        """
class Trajectory:
    """
    Whole-body joint trajectory: samples t, q, qd.
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        """
        Number of samples.
        """
    @property
    def joint_names(self) -> list[str]:
        """
        Joint names (columns).
        """
    @property
    def phases(self) -> list[Phase]:
        """
        Named phases.
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Positions (samples x joints).
        """
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Velocities (samples x joints).
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Sample times [s].
        """
class MotionResult:
    """
    Outcome of one planned motion.
    """
    @property
    def final_error(self) -> float:
        """
        Largest goal error [m or rad].
        """
    @property
    def hard_stops(self) -> int:
        """
        Steps that braked beyond the acceleration limits (their QP was infeasible within them).
        """
    @property
    def max_verticality_error(self) -> float:
        """
        Largest pivot angle error while held [rad].
        """
    @property
    def min_distance(self) -> float:
        """
        Smallest distance seen [m].
        """
    @property
    def reason(self) -> str:
        """
        Why it failed ('' on success).
        """
    @property
    def status(self) -> PlanStatus:
        """
        PlanStatus.
        """
    @property
    def steps(self) -> int:
        """
        Steps taken.
        """
    @property
    def success(self) -> bool:
        """
        True on success.
        """
class MotionSummary:
    """
    One motion of a pick-and-place plan.
    """
    @property
    def final_error(self) -> float:
        """
        [m or rad]
        """
    @property
    def min_distance(self) -> float:
        """
        [m]
        """
    @property
    def name(self) -> str:
        """
        Motion name.
        """
    @property
    def status(self) -> PlanStatus:
        """
        PlanStatus.
        """
    @property
    def steps(self) -> int:
        """
        Steps taken.
        """
class StepTimings:
    """
    Time spent per part of the steps [us], summed.
    """
    @property
    def build_us(self) -> float:
        """
        [us]
        """
    @property
    def distances_us(self) -> float:
        """
        [us]
        """
    @property
    def kinematics_us(self) -> float:
        """
        [us]
        """
    @property
    def pairs(self) -> int:
        """
        Distance pairs used, summed over steps.
        """
    @property
    def rows(self) -> int:
        """
        Inequality rows, summed over steps.
        """
    @property
    def solve_us(self) -> float:
        """
        [us]
        """
    @property
    def steps(self) -> int:
        """
        Steps.
        """
class PickAndPlaceRequest:
    """
    Everything a pick and place needs (SI units, angles in rad).
    """
    def __init__(self) -> None:
        """
        Defaults.
        """
    @property
    def forward_pick(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Horizontal direction at the pick.
        """
    @forward_pick.setter
    def forward_pick(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def forward_place(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Horizontal direction into the place.
        """
    @forward_place.setter
    def forward_place(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def goal_angle(self) -> float | None:
        """
        alpha_g [rad]; None = free.
        """
    @goal_angle.setter
    def goal_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def grasp_force(self) -> float:
        """
        Force of the plan's Grasp command [N].
        """
    @grasp_force.setter
    def grasp_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grasp_time(self) -> float:
        """
        Closing / opening duration [s].
        """
    @grasp_time.setter
    def grasp_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_angle(self) -> bool:
        """
        Keep the grasp angle where it need not change (default True; falls back to free pivoting where that finds no way).
        """
    @hold_angle.setter
    def hold_angle(self, arg0: bool) -> None:
        ...
    @property
    def lift_height(self) -> float:
        """
        Lift after the grasp and above the place [m].
        """
    @lift_height.setter
    def lift_height(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lock_pivot(self) -> bool:
        """
        No pivoting (needs equal fixed angles).
        """
    @lock_pivot.setter
    def lock_pivot(self, arg0: bool) -> None:
        ...
    @property
    def object(self) -> ObjectModel:
        """
        ObjectModel: the object as held.
        """
    @object.setter
    def object(self, arg0: ObjectModel) -> None:
        ...
    @property
    def object_name(self) -> str:
        """
        Its obstacle in the scene at the pick ('' = none).
        """
    @object_name.setter
    def object_name(self, arg0: str) -> None:
        ...
    @property
    def open_margin(self) -> float:
        """
        Opening beyond the object's width [m].
        """
    @open_margin.setter
    def open_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p_WPick(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Grasp point at the pick [m].
        """
    @p_WPick.setter
    def p_WPick(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def p_WPlace(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Grasp point at the place [m].
        """
    @p_WPlace.setter
    def p_WPlace(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def pick_support(self) -> str:
        """
        Obstacle the object stands on at the pick.
        """
    @pick_support.setter
    def pick_support(self, arg0: str) -> None:
        ...
    @property
    def place_support(self) -> str:
        """
        Obstacle it stands on at the place.
        """
    @place_support.setter
    def place_support(self, arg0: str) -> None:
        ...
    @property
    def pregrasp_distance(self) -> float:
        """
        Approach distance along z_T [m].
        """
    @pregrasp_distance.setter
    def pregrasp_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def preplace_distance(self) -> float:
        """
        Stand-off in front of the place [m].
        """
    @preplace_distance.setter
    def preplace_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Start configuration (robot dofs); empty: the scene's.
        """
    @q0.setter
    def q0(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def require_support(self) -> bool:
        """
        The place must be supported (default True).
        """
    @require_support.setter
    def require_support(self, arg0: bool) -> None:
        ...
    @property
    def retreat_distance(self) -> float:
        """
        Retreat along -z_T after release [m].
        """
    @retreat_distance.setter
    def retreat_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start_angle(self) -> float | None:
        """
        alpha_s [rad]; None = free.
        """
    @start_angle.setter
    def start_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def support_tolerance(self) -> float:
        """
        Largest gap between the placed bottom and its support [m].
        """
    @support_tolerance.setter
    def support_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def switching(self) -> ModalitySwitchOptions:
        """
        ModalitySwitchOptions (threshold [rad/s], debounce [s]).
        """
    @switching.setter
    def switching(self, arg0: ModalitySwitchOptions) -> None:
        ...
    @property
    def verify_step(self) -> float:
        """
        Verification resolution [m].
        """
    @verify_step.setter
    def verify_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PickAndPlacePlan:
    """
    A pick-and-place plan: a complete value (planPickAndPlace).
    """
    @property
    def X_WO_pick(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Grasp frame at the pick (4x4).
        """
    @property
    def X_WO_place(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Grasp frame at the place (4x4).
        """
    @property
    def commands(self) -> list[GraspCommandEvent]:
        """
        The controller's whole GraspCommandEvent schedule.
        """
    @property
    def goal_angle(self) -> float:
        """
        alpha_g used [rad].
        """
    @property
    def goal_angle_free(self) -> bool:
        """
        True if the planner chose alpha_g.
        """
    @property
    def hard_stops(self) -> int:
        """
        Steps that braked beyond the acceleration limits (their QP was infeasible within them).
        """
    @property
    def max_verticality_error(self) -> float:
        """
        Largest pivot angle error while held [rad].
        """
    @property
    def min_distance(self) -> float:
        """
        Smallest verified distance [m].
        """
    @property
    def motions(self) -> list[MotionSummary]:
        """
        MotionSummary per motion.
        """
    @property
    def object(self) -> ObjectModel:
        """
        ObjectModel carried.
        """
    @property
    def object_name(self) -> str:
        """
        Its name.
        """
    @property
    def planning_time(self) -> float:
        """
        [s] (measured on failures too)
        """
    @property
    def reason(self) -> str:
        """
        Why it failed ('' on success).
        """
    @property
    def scene_diff(self) -> SceneDiff:
        """
        SceneDiff its execution causes (PlanningScene.apply).
        """
    @property
    def start_angle(self) -> float:
        """
        alpha_s used [rad].
        """
    @property
    def start_angle_free(self) -> bool:
        """
        True if the planner chose alpha_s.
        """
    @property
    def status(self) -> PlanStatus:
        """
        PlanStatus.
        """
    @property
    def success(self) -> bool:
        """
        True on success.
        """
    @property
    def switch_events(self) -> list[GraspCommandEvent]:
        """
        GraspCommandEvents SlipAvoidance / Pivot while held.
        """
    @property
    def timings(self) -> StepTimings:
        """
        StepTimings.
        """
    @property
    def trajectory(self) -> Trajectory:
        """
        Trajectory (robot joints + pivot joint) with phases.
        """
    @property
    def verification_time(self) -> float:
        """
        [s]
        """
class MotionPlanner:
    """
    Velocity-resolved whole-body planner; plans over a PlanningScene it only reads.
    """
    def __init__(self, model: RobotModel, options: PlannerOptions = ..., acm: AllowedCollisionMatrix | None = None) -> None:
        """
        model: RobotModel (copied); acm: an AllowedCollisionMatrix of this robot to reuse (None: computed, ~0.2 s).
        """
    def minimum_distance(self, scene: PlanningScene, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple[float, str]:
        """
        Smallest signed distance [m] over the checked pairs at q, and the pair.
        """
    def plan(self, scene: PlanningScene, goals: list, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], pivot_vertical: bool = True, lock_pivot: bool = False, ignore: collections.abc.Sequence[str] = []) -> tuple:
        """
        Plan one motion from q0 to the goals (dicts with 'kind' position/orientation/axis/joint; see pivotplan.planner) among the scene's obstacles, verified unless options.verify is False. Returns (MotionResult, Trajectory, StepTimings, planning_time [s], verification_time [s]).
        """
    def plan_pick_and_place(self, scene: PlanningScene, request: PickAndPlaceRequest) -> PickAndPlacePlan:
        """
        Plan a pick and place in the scene (read only): a PickAndPlacePlan.
        """
    def set_solver(self, name: str) -> None:
        """
        Switch the QP backend by name, with the planner's tuning of it.
        """
    @property
    def allowed_collisions(self) -> AllowedCollisionMatrix:
        """
        The allowed-collision matrix of the robot links.
        """
    @property
    def joint_names(self) -> list[str]:
        """
        Joint names of the planner's model.
        """
    @property
    def options(self) -> PlannerOptions:
        """
        A copy of the PlannerOptions in use (unset margins resolved to the robot's).
        """
    @property
    def solver_name(self) -> str:
        """
        Name of the QP backend in use.
        """
class IoStatus:
    """
    Status of a device-layer read, write, parse or open.
    
    Members:
    
      Ok
    
      Timeout
    
      Closed
    
      Unsupported
    
      OpenFailed
    
      IoError
    
      BadFrame
    
      BadCrc
    
      TooLong
    
      Dropped
    
      DeviceError
    
      InvalidArgument
    """
    BadCrc: typing.ClassVar[IoStatus]
    BadFrame: typing.ClassVar[IoStatus]
    Closed: typing.ClassVar[IoStatus]
    DeviceError: typing.ClassVar[IoStatus]
    Dropped: typing.ClassVar[IoStatus]
    InvalidArgument: typing.ClassVar[IoStatus]
    IoError: typing.ClassVar[IoStatus]
    Ok: typing.ClassVar[IoStatus]
    OpenFailed: typing.ClassVar[IoStatus]
    Timeout: typing.ClassVar[IoStatus]
    TooLong: typing.ClassVar[IoStatus]
    Unsupported: typing.ClassVar[IoStatus]
    __members__: typing.ClassVar[dict[str, IoStatus]]
    @typing.overload
    def __eq__(self, other: IoStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: IoStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TactileMode:
    """
    Wire protocol of a tactile sensor.
    
    Members:
    
      Raw
    
      Framed
    """
    Framed: typing.ClassVar[TactileMode]
    Raw: typing.ClassVar[TactileMode]
    __members__: typing.ClassVar[dict[str, TactileMode]]
    @typing.overload
    def __eq__(self, other: TactileMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TactileMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TactileState:
    """
    What a tactile reading holds.
    
    Members:
    
      Biasing
    
      Valid
    
      Spike
    """
    Biasing: typing.ClassVar[TactileState]
    Spike: typing.ClassVar[TactileState]
    Valid: typing.ClassVar[TactileState]
    __members__: typing.ClassVar[dict[str, TactileState]]
    @typing.overload
    def __eq__(self, other: TactileState) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TactileState) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TactileFault:
    """
    A fault the sensor emulator injects.
    
    Members:
    
      None_
    
      Garbage
    
      Truncate
    
      Corrupt
    
      Silence
    
      Freeze
    
      Close
    """
    Close: typing.ClassVar[TactileFault]
    Corrupt: typing.ClassVar[TactileFault]
    Freeze: typing.ClassVar[TactileFault]
    Garbage: typing.ClassVar[TactileFault]
    None_: typing.ClassVar[TactileFault]
    Silence: typing.ClassVar[TactileFault]
    Truncate: typing.ClassVar[TactileFault]
    __members__: typing.ClassVar[dict[str, TactileFault]]
    @typing.overload
    def __eq__(self, other: TactileFault) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TactileFault) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class CalibrationKind:
    """
    Model of a tactile calibration.
    
    Members:
    
      Linear
    
      Quadratic
    
      Mlp
    """
    Linear: typing.ClassVar[CalibrationKind]
    Mlp: typing.ClassVar[CalibrationKind]
    Quadratic: typing.ClassVar[CalibrationKind]
    __members__: typing.ClassVar[dict[str, CalibrationKind]]
    @typing.overload
    def __eq__(self, other: CalibrationKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: CalibrationKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TactileReading:
    """
    One reading of a tactile sensor.
    """
    def __init__(self) -> None:
        """
        An empty reading.
        """
    @property
    def seq(self) -> int:
        """
        Sequence number of the sample.
        """
    @property
    def state(self) -> TactileState:
        """
        Biasing, Valid or Spike.
        """
    @property
    def volts(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Bias-removed taxel voltages, grid order [V].
        """
    @property
    def wrench_S(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        Wrench in the sensor frame [N, N m].
        """
    @property
    def wrench_T(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        Wrench in the grasp frame T [N, N m].
        """
class TactileParserStats:
    """
    What the tactile parser dropped.
    """
    @property
    def bad_crc(self) -> int:
        """
        Frames with a wrong CRC.
        """
    @property
    def bad_replies(self) -> int:
        """
        Raw replies abandoned.
        """
    @property
    def garbage_bytes(self) -> int:
        """
        Bytes dropped.
        """
    @property
    def lost_frames(self) -> int:
        """
        Sequence gaps (framed).
        """
    @property
    def repeated(self) -> int:
        """
        Repeated sequence numbers.
        """
    @property
    def samples(self) -> int:
        """
        Samples decoded.
        """
    @property
    def silent(self) -> int:
        """
        Requests with no answer.
        """
    @property
    def truncated(self) -> int:
        """
        Incomplete at the deadline.
        """
class TactileSensorConfig:
    """
    Configuration of the tactile driver.
    """
    def __init__(self) -> None:
        """
        Defaults: raw protocol, finger 0, 2 ms deadline, 0.05 V spikes.
        """
    @property
    def bias_samples(self) -> int:
        """
        Samples averaged.
        """
    @bias_samples.setter
    def bias_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def bias_skip(self) -> int:
        """
        Samples skipped first.
        """
    @bias_skip.setter
    def bias_skip(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def finger(self) -> int:
        """
        0 or 1.
        """
    @finger.setter
    def finger(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def frozen_limit(self) -> int:
        """
        Identical raw samples in a row that mean a frozen sensor (0: off).
        """
    @frozen_limit.setter
    def frozen_limit(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def grasp_width(self) -> float:
        """
        Pad distance [m].
        """
    @grasp_width.setter
    def grasp_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mode(self) -> TactileMode:
        """
        Wire protocol.
        """
    @mode.setter
    def mode(self, arg0: TactileMode) -> None:
        ...
    @property
    def reply_timeout_us(self) -> int:
        """
        [us].
        """
    @reply_timeout_us.setter
    def reply_timeout_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def spike_max_rejects(self) -> int:
        """
        Samples.
        """
    @spike_max_rejects.setter
    def spike_max_rejects(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def spike_threshold(self) -> float:
        """
        [V].
        """
    @spike_threshold.setter
    def spike_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TactileCalibration:
    """
    Tactile calibration: 25 bias-removed volts -> 6-axis wrench.
    """
    @staticmethod
    def from_file(path: str) -> TactileCalibration:
        """
        Load a calibration file; ValueError naming the line of a bad record.
        """
    @staticmethod
    def from_text(text: str, where: str = 'text') -> TactileCalibration:
        """
        Parse calibration text; ValueError naming the line.
        """
    def evaluate_rows(self, volts: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        volts (n, 25) [V] -> wrenches (n, 6) [N, N m]; NaN rows where not finite.
        """
    @property
    def kind(self) -> CalibrationKind:
        """
        Linear, Quadratic or Mlp.
        """
class TactilePadParams:
    """
    The emulated pad's physics.
    """
    def __init__(self) -> None:
        """
        Defaults (see tactile_pad_model.hpp).
        """
    @property
    def layer(self) -> float:
        """
        Elastic layer thickness [m].
        """
    @layer.setter
    def layer(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise(self) -> float:
        """
        Voltage noise std [V].
        """
    @noise.setter
    def noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pad(self) -> PadParams:
        """
        Contact radius and pressure shape.
        """
    @pad.setter
    def pad(self, arg0: PadParams) -> None:
        ...
    @property
    def pitch(self) -> float:
        """
        Taxel spacing [m].
        """
    @pitch.setter
    def pitch(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        Noise seed.
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class TactilePadModel:
    """
    Pressure-distribution model of a soft pad.
    """
    def __init__(self, params: TactilePadParams) -> None:
        """
        Build (ValueError on bad params).
        """
    def sample_rows(self, wrenches_S: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], noisy: bool = True) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Wrenches (n, 6) in the sensor frame -> (n, 25) quantised voltages, grid order [V].
        """
class TactileDevice:
    """
    A tactile sensor on a serial line.
    """
    def __init__(self, device: str, baud: typing.SupportsInt | typing.SupportsIndex, calibration: TactileCalibration, config: TactileSensorConfig) -> None:
        """
        Open the device (ValueError naming it if it cannot be opened).
        """
    def close(self) -> None:
        """
        Close the line.
        """
    def read(self) -> tuple[IoStatus, TactileReading]:
        """
        One exchange: (IoStatus, TactileReading).
        """
    def rebias(self) -> None:
        """
        Take the bias again.
        """
    @property
    def biased(self) -> bool:
        """
        True once the bias is taken.
        """
    @property
    def parser_stats(self) -> TactileParserStats:
        """
        The parser's counters.
        """
class EmulatedTactileSensor:
    """
    An emulated tactile sensor on its own pseudo-terminal.
    """
    @typing.overload
    def __init__(self, finger: typing.SupportsInt | typing.SupportsIndex, pad: TactilePadParams, mode: TactileMode) -> None:
        """
        Create the pty and start serving.
        """
    @typing.overload
    def __init__(self, finger: typing.SupportsInt | typing.SupportsIndex, plant: GripperPlant, pad: TactilePadParams, mode: TactileMode) -> None:
        """
        Create the pty and start serving the finger wrench of `plant` (a GripperPlant) at each request.
        """
    def inject_fault(self, fault: TactileFault, replies: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        The next replies get this fault.
        """
    def set_wrench(self, w_T: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> None:
        """
        The finger's contact wrench now, in T [N, N m].
        """
    def stop(self) -> None:
        """
        Stop serving.
        """
    @property
    def path(self) -> str:
        """
        Terminal path to open.
        """
    @property
    def reads_plant(self) -> bool:
        """
        The wrench comes from a GripperPlant.
        """
    @property
    def requests(self) -> int:
        """
        Requests served.
        """
class WsgCommand:
    """
    WSG command ids (0xB0/0xB1: our streaming extension).
    
    Members:
    
      Loop
    
      Disconnect
    
      Homing
    
      Move
    
      Stop
    
      FastStop
    
      AckFault
    
      Grasp
    
      Release
    
      SetForceLimit
    
      GetForceLimit
    
      GetGraspState
    
      GetWidth
    
      GetSpeed
    
      GetForce
    
      StreamForce
    
      StreamSpeed
    """
    AckFault: typing.ClassVar[WsgCommand]
    Disconnect: typing.ClassVar[WsgCommand]
    FastStop: typing.ClassVar[WsgCommand]
    GetForce: typing.ClassVar[WsgCommand]
    GetForceLimit: typing.ClassVar[WsgCommand]
    GetGraspState: typing.ClassVar[WsgCommand]
    GetSpeed: typing.ClassVar[WsgCommand]
    GetWidth: typing.ClassVar[WsgCommand]
    Grasp: typing.ClassVar[WsgCommand]
    Homing: typing.ClassVar[WsgCommand]
    Loop: typing.ClassVar[WsgCommand]
    Move: typing.ClassVar[WsgCommand]
    Release: typing.ClassVar[WsgCommand]
    SetForceLimit: typing.ClassVar[WsgCommand]
    Stop: typing.ClassVar[WsgCommand]
    StreamForce: typing.ClassVar[WsgCommand]
    StreamSpeed: typing.ClassVar[WsgCommand]
    __members__: typing.ClassVar[dict[str, WsgCommand]]
    @typing.overload
    def __eq__(self, other: WsgCommand) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: WsgCommand) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class WsgStatus:
    """
    WSG reply status codes (0 = success).
    
    Members:
    
      Success
    
      NotAvailable
    
      NoSensor
    
      NotInitialized
    
      AlreadyRunning
    
      FeatureNotSupported
    
      InconsistentData
    
      Timeout
    
      ReadError
    
      WriteError
    
      InsufficientResources
    
      ChecksumError
    
      NoParamExpected
    
      NotEnoughParams
    
      CmdUnknown
    
      CmdFormatError
    
      AccessDenied
    
      AlreadyOpen
    
      CmdFailed
    
      CmdAborted
    
      InvalidHandle
    
      NotFound
    
      NotOpen
    
      IoError
    
      InvalidParameter
    
      IndexOutOfBounds
    
      CmdPending
    
      Overrun
    
      RangeError
    
      AxisBlocked
    
      FileExists
    """
    AccessDenied: typing.ClassVar[WsgStatus]
    AlreadyOpen: typing.ClassVar[WsgStatus]
    AlreadyRunning: typing.ClassVar[WsgStatus]
    AxisBlocked: typing.ClassVar[WsgStatus]
    ChecksumError: typing.ClassVar[WsgStatus]
    CmdAborted: typing.ClassVar[WsgStatus]
    CmdFailed: typing.ClassVar[WsgStatus]
    CmdFormatError: typing.ClassVar[WsgStatus]
    CmdPending: typing.ClassVar[WsgStatus]
    CmdUnknown: typing.ClassVar[WsgStatus]
    FeatureNotSupported: typing.ClassVar[WsgStatus]
    FileExists: typing.ClassVar[WsgStatus]
    InconsistentData: typing.ClassVar[WsgStatus]
    IndexOutOfBounds: typing.ClassVar[WsgStatus]
    InsufficientResources: typing.ClassVar[WsgStatus]
    InvalidHandle: typing.ClassVar[WsgStatus]
    InvalidParameter: typing.ClassVar[WsgStatus]
    IoError: typing.ClassVar[WsgStatus]
    NoParamExpected: typing.ClassVar[WsgStatus]
    NoSensor: typing.ClassVar[WsgStatus]
    NotAvailable: typing.ClassVar[WsgStatus]
    NotEnoughParams: typing.ClassVar[WsgStatus]
    NotFound: typing.ClassVar[WsgStatus]
    NotInitialized: typing.ClassVar[WsgStatus]
    NotOpen: typing.ClassVar[WsgStatus]
    Overrun: typing.ClassVar[WsgStatus]
    RangeError: typing.ClassVar[WsgStatus]
    ReadError: typing.ClassVar[WsgStatus]
    Success: typing.ClassVar[WsgStatus]
    Timeout: typing.ClassVar[WsgStatus]
    WriteError: typing.ClassVar[WsgStatus]
    __members__: typing.ClassVar[dict[str, WsgStatus]]
    @typing.overload
    def __eq__(self, other: WsgStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: WsgStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class WsgGraspState:
    """
    WSG grasp states.
    
    Members:
    
      Idle
    
      Grasping
    
      NoPartFound
    
      PartLost
    
      Holding
    
      Releasing
    
      Positioning
    
      Error
    """
    Error: typing.ClassVar[WsgGraspState]
    Grasping: typing.ClassVar[WsgGraspState]
    Holding: typing.ClassVar[WsgGraspState]
    Idle: typing.ClassVar[WsgGraspState]
    NoPartFound: typing.ClassVar[WsgGraspState]
    PartLost: typing.ClassVar[WsgGraspState]
    Positioning: typing.ClassVar[WsgGraspState]
    Releasing: typing.ClassVar[WsgGraspState]
    __members__: typing.ClassVar[dict[str, WsgGraspState]]
    @typing.overload
    def __eq__(self, other: WsgGraspState) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: WsgGraspState) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GripperTransport:
    """
    The transport of a GripperClient.
    
    Members:
    
      None_
    
      Tcp
    
      Serial
    
      Can
    
      External
    """
    Can: typing.ClassVar[GripperTransport]
    External: typing.ClassVar[GripperTransport]
    None_: typing.ClassVar[GripperTransport]
    Serial: typing.ClassVar[GripperTransport]
    Tcp: typing.ClassVar[GripperTransport]
    __members__: typing.ClassVar[dict[str, GripperTransport]]
    @typing.overload
    def __eq__(self, other: GripperTransport) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GripperTransport) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class WsgDecoderStats:
    """
    Counters of a WsgDecoder.
    """
    @property
    def bad_crc(self) -> int:
        """
        candidates rejected by the CRC
        """
    @property
    def dropped_bytes(self) -> int:
        """
        bytes discarded
        """
    @property
    def frames(self) -> int:
        """
        frames accepted
        """
    @property
    def too_long(self) -> int:
        """
        length fields above max_payload
        """
class WsgDecoder:
    """
    Streaming WSG frame decoder (resynchronising).
    """
    def __init__(self, max_payload: typing.SupportsInt | typing.SupportsIndex = 64) -> None:
        """
        max_payload [bytes]
        """
    def feed(self, data: bytes) -> list:
        """
        Feed bytes; returns the completed frames as (id, payload) tuples.
        """
    def reset(self) -> None:
        """
        Forget a partial frame.
        """
    @property
    def stats(self) -> WsgDecoderStats:
        """
        WsgDecoderStats
        """
class CanReassemblyStats:
    """
    Counters of a CanReassembler.
    """
    @property
    def bad_frames(self) -> int:
        """
        dlc > 8
        """
    @property
    def foreign_frames(self) -> int:
        """
        other identifiers
        """
    @property
    def frames(self) -> int:
        """
        frames taken
        """
    @property
    def overflow_bytes(self) -> int:
        """
        lost (queue full)
        """
class CanReassembler:
    """
    Collects the data bytes of CAN frames on one id.
    """
    def __init__(self, id: typing.SupportsInt | typing.SupportsIndex, capacity: typing.SupportsInt | typing.SupportsIndex = 1024) -> None:
        """
        id: identifier taken; capacity [bytes]
        """
    def push(self, id: typing.SupportsInt | typing.SupportsIndex, data: bytes, extended: bool = False) -> None:
        """
        Take one frame (more than 8 data bytes: counted as bad).
        """
    def read(self) -> bytes:
        """
        All buffered bytes.
        """
    @property
    def stats(self) -> CanReassemblyStats:
        """
        CanReassemblyStats
        """
class WsgStreamState:
    """
    State in a streaming reply.
    """
    def __init__(self) -> None:
        ...
    @property
    def force_n(self) -> float:
        """
        grasp force [N]
        """
    @property
    def grasp(self) -> WsgGraspState:
        """
        WsgGraspState
        """
    @property
    def seq(self) -> int:
        """
        sequence number echoed
        """
    @property
    def speed_mm_s(self) -> float:
        """
        finger speed [mm/s]
        """
    @property
    def width_mm(self) -> float:
        """
        opening width [mm]
        """
class GripperClientOptions:
    """
    GripperClient timeouts and backoff [us].
    """
    def __init__(self) -> None:
        ...
    @property
    def backoff_initial_us(self) -> int:
        """
        first reconnect wait [us]
        """
    @backoff_initial_us.setter
    def backoff_initial_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def backoff_max_us(self) -> int:
        """
        longest reconnect wait [us]
        """
    @backoff_max_us.setter
    def backoff_max_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def command_timeout_us(self) -> int:
        """
        other commands [us]
        """
    @command_timeout_us.setter
    def command_timeout_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def connect_timeout_us(self) -> int:
        """
        TCP connect [us]
        """
    @connect_timeout_us.setter
    def connect_timeout_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_payload(self) -> int:
        """
        largest reply payload [bytes]
        """
    @max_payload.setter
    def max_payload(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reply_timeout_us(self) -> int:
        """
        streaming reply wait [us]
        """
    @reply_timeout_us.setter
    def reply_timeout_us(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GripperClientStats:
    """
    Counters of a GripperClient.
    """
    @property
    def commands(self) -> int:
        """
        requests sent
        """
    @property
    def connect_failures(self) -> int:
        """
        failed attempts
        """
    @property
    def device_errors(self) -> int:
        """
        non-zero final status
        """
    @property
    def id_mismatches(self) -> int:
        """
        replies to another command
        """
    @property
    def late_replies(self) -> int:
        """
        late streaming replies that show a live gripper (newer than the last one)
        """
    @property
    def link_losses(self) -> int:
        """
        links found closed
        """
    @property
    def reconnects(self) -> int:
        """
        successful reconnections
        """
    @property
    def stale_replies(self) -> int:
        """
        late streaming replies
        """
    @property
    def timeouts(self) -> int:
        """
        no final reply in time
        """
class GripperClient:
    """
    Host side of the WSG protocol (TCP, serial, SocketCAN).
    """
    def __init__(self, options: GripperClientOptions = ...) -> None:
        ...
    def acknowledge(self) -> IoStatus:
        """
        AckFault: leave the fault state.
        """
    def command(self, id: WsgCommand, payload: bytes = b'', timeout_us: typing.SupportsInt | typing.SupportsIndex = -1) -> tuple[IoStatus, WsgStatus, bytes]:
        """
        Send a command; returns (IoStatus, WsgStatus of the last final reply, reply data after the status).
        """
    def connect_can(self, iface: str, can_id: typing.SupportsInt | typing.SupportsIndex) -> IoStatus:
        """
        SocketCAN: requests on can_id, replies on can_id + 1 (Unsupported without CAN).
        """
    def connect_serial(self, device: str, baud: typing.SupportsInt | typing.SupportsIndex) -> IoStatus:
        """
        Open a serial line [bit/s].
        """
    def connect_tcp(self, host: str, port: typing.SupportsInt | typing.SupportsIndex) -> IoStatus:
        """
        Connect over TCP (WSG port 1000).
        """
    def disconnect(self) -> IoStatus:
        """
        Announce the disconnect and close.
        """
    def grasp_state(self) -> tuple[IoStatus, WsgGraspState]:
        """
        (IoStatus, WsgGraspState).
        """
    def read_value(self, id: WsgCommand) -> tuple[IoStatus, float]:
        """
        GetWidth [mm] / GetSpeed [mm/s] / GetForce [N] / GetForceLimit [N]: (IoStatus, value).
        """
    def reconnect(self) -> IoStatus:
        """
        Reconnect if the backoff has passed (Timeout if not).
        """
    def stream_force(self, force_n: typing.SupportsFloat | typing.SupportsIndex) -> tuple[IoStatus, WsgStreamState]:
        """
        One period of force control [N]: (IoStatus, WsgStreamState).
        """
    def stream_speed(self, speed_mm_s: typing.SupportsFloat | typing.SupportsIndex) -> tuple[IoStatus, WsgStreamState]:
        """
        One period of speed control [mm/s]: (IoStatus, WsgStreamState).
        """
    @property
    def connected(self) -> bool:
        """
        The link is open.
        """
    @property
    def decoder_stats(self) -> WsgDecoderStats:
        """
        WsgDecoderStats
        """
    @property
    def faulted(self) -> bool:
        """
        The gripper is in its fault state (acknowledge()).
        """
    @property
    def last_errno(self) -> int:
        """
        errno of the last transport failure.
        """
    @property
    def last_grasp_state(self) -> WsgGraspState:
        """
        Last WsgGraspState seen.
        """
    @property
    def last_status(self) -> WsgStatus:
        """
        WsgStatus of the last final reply.
        """
    @property
    def stats(self) -> GripperClientStats:
        """
        GripperClientStats
        """
    @property
    def transport(self) -> GripperTransport:
        """
        GripperTransport
        """
class GripperFaults:
    """
    Faults the gripper emulator applies to its next reply.
    """
    def __init__(self) -> None:
        ...
    @property
    def bad_crc(self) -> bool:
        """
        alter the CRC field
        """
    @bad_crc.setter
    def bad_crc(self, arg0: bool) -> None:
        ...
    @property
    def close_line(self) -> bool:
        """
        close the connection
        """
    @close_line.setter
    def close_line(self, arg0: bool) -> None:
        ...
    @property
    def corrupt(self) -> bool:
        """
        flip a payload bit
        """
    @corrupt.setter
    def corrupt(self, arg0: bool) -> None:
        ...
    @property
    def error_status(self) -> int:
        """
        answer with this status (0: none)
        """
    @error_status.setter
    def error_status(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def garbage_bytes(self) -> int:
        """
        random bytes before the reply
        """
    @garbage_bytes.setter
    def garbage_bytes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def part_lost(self) -> bool:
        """
        drop the held object
        """
    @part_lost.setter
    def part_lost(self, arg0: bool) -> None:
        ...
    @property
    def replay(self) -> bool:
        """
        send the last streaming reply again instead of answering
        """
    @replay.setter
    def replay(self, arg0: bool) -> None:
        ...
    @property
    def silent(self) -> bool:
        """
        do not answer
        """
    @silent.setter
    def silent(self, arg0: bool) -> None:
        ...
    @property
    def truncate(self) -> bool:
        """
        send half of the reply
        """
    @truncate.setter
    def truncate(self, arg0: bool) -> None:
        ...
class GripperEmulatorOptions:
    """
    Gripper emulator options.
    """
    def __init__(self) -> None:
        ...
    @property
    def force_limit_n(self) -> float:
        """
        initial force limit [N]
        """
    @force_limit_n.setter
    def force_limit_n(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lockstep(self) -> bool:
        """
        one sensor period per streaming request
        """
    @lockstep.setter
    def lockstep(self, arg0: bool) -> None:
        ...
    @property
    def max_payload(self) -> int:
        """
        largest request payload [bytes]
        """
    @max_payload.setter
    def max_payload(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GripperPlant:
    """
    GraspSim + tool motion stepped at the sensor rate (the emulator's hardware).
    """
    def __init__(self, params: typing.Any, object: typing.Any, gripper: typing.Any, sensor: typing.Any, motion: typing.Any = None) -> None:
        """
        params: GraspSimParams, object: ObjectModel, gripper: GripperModelParams, sensor: TactileSensorParams, motion: ToolMotion played from each grasp (None: the tool held still).
        """
    def finger_wrench(self, finger: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Finger wrench in T [N, N m] (6,).
        """
    def record(self, max_samples: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Keep the sample after each step from now on (at most max_samples; 0: stop); each grasp starts the trace anew.
        """
    def sample(self) -> dict:
        """
        The plant now: dict t [s], theta, theta_vertical [rad], omega [rad/s], slip [m], force [N], reference, holding.
        """
    def set_grasp_angle(self, theta: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Object angle relative to the fingers at the next grasp [rad].
        """
    def trace(self) -> dict:
        """
        The recorded samples: dict of arrays t, theta, theta_vertical, omega, slip, force, reference, holding (as in sample()).
        """
    @property
    def drop_time(self) -> float:
        """
        When it fell, on the motion's clock [s] (-1: it did not).
        """
    @property
    def force(self) -> float:
        """
        Grasp force [N].
        """
    @property
    def holding(self) -> bool:
        """
        An object is held.
        """
    @property
    def lost(self) -> bool:
        """
        A held object fell or was lost since the last grasp.
        """
    @property
    def period(self) -> float:
        """
        1 / sensor rate [s].
        """
    @property
    def time(self) -> float:
        """
        Time on the motion's clock [s] (restarts at each grasp).
        """
    @property
    def width(self) -> float:
        """
        Gap between the pads [m].
        """
class GripperEmulator:
    """
    WSG gripper emulator (TCP on 127.0.0.1, pty) over a GripperPlant.
    """
    def __init__(self, plant: GripperPlant, options: GripperEmulatorOptions = ...) -> None:
        ...
    def finger_wrench(self, finger: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Finger wrench in T [N, N m] (6,).
        """
    def inject(self, faults: GripperFaults) -> None:
        """
        Faults for the next reply.
        """
    def start_pty(self) -> str:
        """
        Serve a pseudo-terminal; returns its device path.
        """
    def start_tcp(self, port: typing.SupportsInt | typing.SupportsIndex = 0) -> int:
        """
        Listen on 127.0.0.1:port (0: free port); returns the port.
        """
    def stop(self) -> None:
        """
        Stop serving (an unannounced link faults the gripper).
        """
    @property
    def commands_served(self) -> int:
        """
        Requests handled.
        """
    @property
    def faulted(self) -> bool:
        """
        In the fault state.
        """
    @property
    def force_limit(self) -> float:
        """
        Grasp force limit [N].
        """
    @property
    def grasp_state(self) -> WsgGraspState:
        """
        WsgGraspState
        """
    @property
    def running(self) -> bool:
        """
        Serving.
        """
class ToolMotion:
    """
    Tool (T) motion: time series of poses X_WT with accelerations.
    """
    def __init__(self, t: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], X_WT: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]], a_WT: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] = ..., w_WT: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] = ..., dw_WT: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] = ...) -> None:
        """
        t [s] (N, increasing), X_WT (N 4x4 poses), and optionally a_WT [m/s^2], w_WT [rad/s], dw_WT [rad/s^2] as (N, 3) in W; without them they come from finite differences of the poses (so a planned trajectory's FK can drive the sim).
        """
    def sample(self, t: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        Interpolated sample at t [s]: dict X_WT, a_WT, w_WT, dw_WT.
        """
    @property
    def end_time(self) -> float:
        """
        [s]
        """
    @property
    def start_time(self) -> float:
        """
        [s]
        """
class GripperModelParams:
    """
    Speed-controlled gripper with a force loop (SI).
    """
    def __init__(self) -> None:
        """
        Defaults (WSG-50-like).
        """
    @property
    def delay(self) -> float:
        """
        Command delay [s].
        """
    @delay.setter
    def delay(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def force_gain(self) -> float:
        """
        Force loop gain [(m/s)/N].
        """
    @force_gain.setter
    def force_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lag(self) -> float:
        """
        Speed lag time constant [s].
        """
    @lag.setter
    def lag(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_force(self) -> float:
        """
        Force limit [N].
        """
    @max_force.setter
    def max_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_opening(self) -> float:
        """
        Gap limit [m].
        """
    @max_opening.setter
    def max_opening(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed(self) -> float:
        """
        Speed limit [m/s].
        """
    @max_speed.setter
    def max_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stiffness(self) -> float:
        """
        Finger + pad stiffness [N/m].
        """
    @stiffness.setter
    def stiffness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TactileSensorParams:
    """
    Tactile sensor noise model (SI).
    """
    def __init__(self) -> None:
        """
        Defaults (500 Hz).
        """
    @property
    def force_bias(self) -> float:
        """
        Tangential force bias [N].
        """
    @force_bias.setter
    def force_bias(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def force_noise(self) -> float:
        """
        Force noise std [N].
        """
    @force_noise.setter
    def force_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate(self) -> float:
        """
        Sample rate [Hz].
        """
    @rate.setter
    def rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        Noise seed.
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def torque_bias(self) -> float:
        """
        Torsion bias [N m].
        """
    @torque_bias.setter
    def torque_bias(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def torque_noise(self) -> float:
        """
        Moment noise std [N m].
        """
    @torque_noise.setter
    def torque_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GraspSimParams:
    """
    True contact and integration parameters (SI).
    """
    def __init__(self) -> None:
        """
        Defaults.
        """
    @property
    def dt(self) -> float:
        """
        Internal step [s].
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gravity_W(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Gravity in W [m/s^2].
        """
    @gravity_W.setter
    def gravity_W(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def mu(self) -> float:
        """
        True (kinetic, Coulomb) friction coefficient [-].
        """
    @mu.setter
    def mu(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pad(self) -> PadParams:
        """
        True PadParams (both fingers).
        """
    @pad.setter
    def pad(self, arg0: PadParams) -> None:
        ...
    @property
    def pad_radius(self) -> float:
        """
        Pad half-size, bound of the patch radius [m].
        """
    @pad_radius.setter
    def pad_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pad_shear_modulus(self) -> float:
        """
        Shear modulus of the pad elastomer [Pa] (elastic pads, Mindlin); 0: rigid.
        """
    @pad_shear_modulus.setter
    def pad_shear_modulus(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def static_ratio(self) -> float:
        """
        Static / kinetic friction [-], in [1, 2].
        """
    @static_ratio.setter
    def static_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def viscous_torsion(self) -> float:
        """
        Per-pad torsional viscosity [N m s/rad] (sensed).
        """
    @viscous_torsion.setter
    def viscous_torsion(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def viscous_translation(self) -> float:
        """
        Per-pad translational viscosity [N s/m] (sensed).
        """
    @viscous_translation.setter
    def viscous_translation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GraspSim:
    """
    Object-in-fingers simulation closed around a SlipController.
    """
    def __init__(self, params: GraspSimParams, object: ObjectModel, gripper: GripperModelParams, sensor: TactileSensorParams) -> None:
        """
        Validate (ValueError naming the field).
        """
    def outside_face(self, s: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], theta: typing.SupportsFloat | typing.SupportsIndex, r: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        True if the pad centre at slide s = (s_y, s_z) [m] (in T) and object angle theta [rad] lies farther than r [m] outside the object's face (the object has left).
        """
    def run(self, controller: SlipController, motion: ToolMotion, events: collections.abc.Sequence[tuple[typing.SupportsFloat | typing.SupportsIndex, str, typing.SupportsFloat | typing.SupportsIndex]], duration: typing.SupportsFloat | typing.SupportsIndex, theta0: typing.SupportsFloat | typing.SupportsIndex = 0.0, force0: typing.SupportsFloat | typing.SupportsIndex = 0.0, correction: PivotCorrection | None = None, planned_t: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], planned_angle: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = []) -> dict:
        """
        Run for duration [s]; events = [(t [s], command, value [N])] with command in grasp, hold, slip_avoidance, slip_avoidance_dynamic, pivot, release, open. theta0: initial object angle [rad]; force0: initial squeeze [N] (0: pads just touching). correction: a PivotCorrection closed into the loop, with the plan's pivot angle planned_angle [rad] at times planned_t [s] (motion clock). Returns a dict of arrays at the sensor rate: t, theta, theta_vertical, omega, slip, fn, fn_measured, fn_sa, fn_gp, force_cmd, omega_est, tool_angle, mode (GraspMode ints), wrench0/1 (N x 6), and dropped, drop_time; with a correction also theta_est, theta_planned, correcting (0/1) and corrections (windows opened).
        """
    @property
    def object(self) -> ObjectModel:
        """
        The ObjectModel held (a copy; its face and inertia drive the sim).
        """
def approach_angle(R_WT: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"], forward_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> float:
    """
    Angle alpha [rad] between the approach axis z_T and the downward vertical, negative toward forward_W (the paper's sign: -pi/2 points into the shelf).
    """
def bottom_z(shape: Shape, X_WS: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> float:
    """
    Lowest point [m] of a primitive shape at X_WS (4x4).
    """
def can_fragment(id: typing.SupportsInt | typing.SupportsIndex, data: bytes) -> list:
    """
    Split a message into CAN frames on `id`: a list of (id, extended, data <= 8 bytes).
    """
def command_name(command: GraspCommand) -> str:
    """
    The command's name: 'open', 'grasp', 'slip_avoidance', 'pivot', ...
    """
def derive_switch_events(t: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], pivot_velocity: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], holding: collections.abc.Sequence[bool], options: ModalitySwitchOptions = ...) -> list[GraspCommandEvent]:
    """
    Switch events (GraspCommandEvent: SlipAvoidance or Pivot) from sample times [s], the pivot velocity [rad/s] and held flags.
    """
def encode_wsg_frame(id: typing.SupportsInt | typing.SupportsIndex, payload: bytes) -> bytes:
    """
    One WSG frame: preamble, id, length, payload, CRC.
    """
def grasp_frame(p_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], forward_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    Grasp frame O (4x4) at grasp point p_W [m] for a horizontal forward direction: x_O = forward x z_W (closing axis), y_O = -forward, z_O = down.
    """
def parse_command(name: str) -> GraspCommand:
    """
    The GraspCommand named `name` (ValueError if none).
    """
def validate_planner_options(options: PlannerOptions) -> None:
    """
    ValueError naming the first PlannerOptions field out of range (MotionPlanner checks the same).
    """
def validate_request(request: PickAndPlaceRequest, robot_dof: typing.SupportsInt | typing.SupportsIndex) -> None:
    """
    ValueError naming the first field of the PickAndPlaceRequest out of range.
    """
def validate_request_in_scene(request: PickAndPlaceRequest, scene: PlanningScene) -> None:
    """
    ValueError if the request does not fit the PlanningScene: an obstacle named like the object that is not the object at the pick, unknown support names, or (require_support) nothing supporting the object at the place (the message names the nearest surface).
    """
def version() -> str:
    """
    The version of the C++ core, e.g. '0.1.0'.
    """
def wsg_crc(data: bytes) -> int:
    """
    CRC16 of the WSG frame (table 0x1021, reflected update, init 0xFFFF).
    """
