"""From the ALMemory examples: a value inserted and read back, an event subscribed to and raised, the keys listed."""
import sys
import time

from zenoqi import connect  # NAOqi: import qi


def main(session):
    memory_service = session.service("ALMemory")
    memory_service.insertData("myExampleKey", [1, 2, 3])
    print("read back:", memory_service.getData("myExampleKey"))
    heard = []
    subscriber = memory_service.subscriber("myExampleEvent")
    subscriber.signal.connect(heard.append)
    memory_service.raiseEvent("myExampleEvent", "hello")
    deadline = time.time() + 5.0
    while not heard and time.time() < deadline:
        time.sleep(0.05)
    print("heard:", heard)
    print("listed:", "myExampleKey" in memory_service.getDataListName())
    print("events:", "myExampleEvent" in memory_service.getEventList())


if __name__ == "__main__":
    main(connect(sys.argv[1]))  # NAOqi: session = qi.Session(); session.connect("tcp://" + sys.argv[1] + ":9559")
