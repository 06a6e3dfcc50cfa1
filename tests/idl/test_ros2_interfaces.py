#!/usr/bin/env python3
"""The ROS 2 interface package agrees with idl/, and the check sees each kind of difference.

    test_ros2_interfaces.py SOURCE_DIR      (ctest: ros2_interfaces)
"""
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ros2_interfaces  # noqa: E402

SOURCE_DIR = None


class Ros2Interfaces(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="curvetrack-ros2-interfaces-")
        self.idl = os.path.join(self.tmp, "idl")
        self.pkg = os.path.join(self.tmp, "curvetrack_msgs")
        shutil.copytree(os.path.join(SOURCE_DIR, "idl"), self.idl, ignore=shutil.ignore_patterns("ros2", "include"))
        shutil.copytree(os.path.join(SOURCE_DIR, "idl", "ros2", "curvetrack_msgs"), self.pkg)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def edit(self, path, old, new):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        self.assertIn(old, text, path)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace(old, new, 1))

    def msg(self, name):
        return os.path.join(self.pkg, "msg", name + ".msg")

    def assertDiffers(self, *parts):
        errors = ros2_interfaces.check(self.idl, self.pkg)
        self.assertTrue(any(all(p in e for p in parts) for e in errors), f"no error with {parts} in {errors}")

    def test_the_repository_agrees(self):
        self.assertEqual(ros2_interfaces.check(os.path.join(SOURCE_DIR, "idl"),
                                               os.path.join(SOURCE_DIR, "idl", "ros2", "curvetrack_msgs")), [])

    def test_the_dependency_msgs_are_ros2s_types(self):
        source = os.path.join(SOURCE_DIR, "idl", "ros2", "dependencies")
        self.assertEqual(ros2_interfaces.check_dependencies(source), [])
        deps = os.path.join(self.tmp, "dependencies")
        shutil.copytree(source, deps)
        header = os.path.join(deps, "std_msgs", "msg", "Header.msg")
        self.edit(header, "string frame_id", "string frame")
        errors = ros2_interfaces.check_dependencies(deps)
        self.assertTrue(any("Header.msg" in e and "('frame', 'string')" in e for e in errors), errors)
        os.remove(os.path.join(deps, "builtin_interfaces", "msg", "Time.msg"))
        self.assertIn(f"{deps}: no builtin_interfaces/msg/Time.msg", ros2_interfaces.check_dependencies(deps))
        shutil.copy(header, os.path.join(deps, "std_msgs", "msg", "String.msg"))
        self.assertTrue(any("String.msg: no IDL struct stands for std_msgs/String" in e
                            for e in ros2_interfaces.check_dependencies(deps)))

    def test_every_topic_type_has_a_msg(self):
        topic_types = sorted(f[:-4] for f in os.listdir(self.idl) if f.endswith(".idl") and f not in ("Header.idl", "Time.idl"))
        self.assertEqual(len(topic_types), 16)
        for t in topic_types:
            self.assertTrue(os.path.exists(self.msg(t)), t)

    def test_an_idl_field_of_another_type(self):
        self.edit(os.path.join(self.idl, "VehicleState.idl"), "    double psi_rate;", "    float psi_rate;")
        self.assertDiffers("VehicleState.msg", "field 6", "float32 psi_rate")

    def test_a_msg_field_renamed(self):
        self.edit(self.msg("Gnss"), "float64 vz", "float64 v_z")
        self.assertDiffers("Gnss.msg", "v_z", "the IDL has 'float64 vz'")

    def test_a_field_added_on_one_side_only(self):
        self.edit(os.path.join(self.idl, "Imu.idl"), "    double yaw_rate_std;", "    double yaw_rate_std;\n    double extra;")
        self.assertDiffers("Imu.msg", "'extra'", "missing")
        self.setUp()
        self.edit(self.msg("Airspeed"), "float64 airspeed_std", "float64 airspeed_std\nuint8 extra")
        self.assertDiffers("Airspeed.msg", "'extra'", "not in the IDL struct")

    def test_array_sequence_and_bound(self):
        self.edit(self.msg("Policy"), "float64[9] q", "float64[] q")
        self.assertDiffers("Policy.msg", "float64[] q", "float64[9] q")
        self.edit(self.msg("Path"), "Point2[] control_points", "Point2[<=100] control_points")
        self.assertDiffers("Path.msg", "Point2[<=100]", "Point2[] control_points")

    def test_a_struct_without_msg_and_a_msg_without_struct(self):
        os.remove(self.msg("Point2"))
        self.assertDiffers("no Point2.msg")
        shutil.copy(self.msg("Clock"), self.msg("Extra"))
        self.assertDiffers("Extra.msg", "no struct")
        self.assertDiffers("CMakeLists.txt", "rosidl_generate_interfaces lists")

    def test_header_must_stay_std_msgs_header(self):
        self.edit(os.path.join(self.idl, "Header.idl"), "string frame_id;", "string frame;")
        self.assertDiffers("curvetrack_msgs::msg::Header is not field for field std_msgs/Header")

    def test_constants(self):
        idl = os.path.join(self.idl, "Gnss.idl")
        self.edit(idl, "@final\nstruct Gnss", "module Gnss_Constants {\n    const uint8 FIX_NONE = 0;\n};\n\n@final\nstruct Gnss")
        self.assertDiffers("Gnss.msg", "constant FIX_NONE", "missing")
        self.edit(self.msg("Gnss"), "std_msgs/Header header", "uint8 FIX_NONE=1\nstd_msgs/Header header")
        self.assertDiffers("Gnss.msg", "uint8 FIX_NONE=1", "FIX_NONE=0")
        self.edit(self.msg("Gnss"), "uint8 FIX_NONE=1", "uint8 FIX_NONE=0")
        self.assertEqual(ros2_interfaces.check(self.idl, self.pkg), [])
        self.edit(self.msg("Gnss"), "uint8 FIX_NONE=0", "uint8 FIX_NONE=0\nuint8 FIX_OTHER=2")
        self.assertDiffers("Gnss.msg", "FIX_OTHER", "not in the IDL module Gnss_Constants")

    def test_rosidl_naming_rules(self):
        self.edit(self.msg("Imu"), "float64 yaw_rate_std", "float64 yawRateStd")
        self.assertDiffers("Imu.msg", "yawRateStd", "lower_snake_case")

    def test_package_files(self):
        self.edit(os.path.join(self.pkg, "package.xml"), "<depend>std_msgs</depend>", "")
        self.assertDiffers("package.xml", "std_msgs")
        self.edit(os.path.join(self.pkg, "CMakeLists.txt"), "DEPENDENCIES builtin_interfaces std_msgs", "DEPENDENCIES std_msgs")
        self.assertDiffers("CMakeLists.txt", "builtin_interfaces")

    def test_an_idl_construct_outside_the_subset_is_reported(self):
        self.edit(os.path.join(self.idl, "Imu.idl"), "@final\nstruct Imu", "enum Mode { A, B };\n@final\nstruct Imu")
        self.assertDiffers("Imu.idl", "'enum' is not in the subset")


if __name__ == "__main__":
    SOURCE_DIR = sys.argv.pop(1)
    unittest.main(verbosity=2)
