"""From the ALMemory sensor examples: the feet's FSR weight and the trunk's inertial angles, by their NAOqi keys."""
import sys

from zenoqi import connect  # NAOqi: import qi


def main(session):
    memory_service = session.service("ALMemory")
    left = memory_service.getData("Device/SubDeviceList/LFoot/FSR/TotalWeight/Sensor/Value")
    right = memory_service.getData("Device/SubDeviceList/RFoot/FSR/TotalWeight/Sensor/Value")
    print("weight on the feet:", left + right)
    angles = memory_service.getListData(["Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value",
                                         "Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value"])
    print("trunk angles:", angles)
    print("battery:", memory_service.getData("Device/SubDeviceList/Battery/Charge/Sensor/Value"))


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
